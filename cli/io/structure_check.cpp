#include "structure_check.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>

#include "file_checks.hpp"

namespace fur::cli::io {
namespace fs = std::filesystem;

// In one read of the size the file has (a byte at a time, a 72 MB file took
// 0.7 s): a file that changes meanwhile reads as far as it goes.
Bytes read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) cannot_read(file, std::strerror(errno));
  const std::streamoff size = in.tellg();
  if (size < 0) cannot_read(file, "reading failed");
  Bytes bytes(static_cast<std::size_t>(size));
  in.seekg(0);
  in.read(reinterpret_cast<char*>(bytes.data()), size);
  if (in.bad()) cannot_read(file, "reading failed");
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  return bytes;
}

std::optional<StructureCheck> check_structure(FileFormat format, const fs::path& file) {
  switch (format) {
    case FileFormat::png: return check_png(read_bytes(file));
    case FileFormat::jpeg: return check_jpeg(read_bytes(file));
    case FileFormat::pnm: return check_pnm(read_bytes(file));
    case FileFormat::rgbe:  // read_radiance checks every scanline as it decodes it
    case FileFormat::tiff:
    case FileFormat::exr: break;
  }
  return std::nullopt;
}

StructureCheck damaged(StructureCheck check, std::string why) {
  check.damage = std::move(why);
  return check;
}

unsigned read_be16(const Bytes& bytes, std::size_t at) {
  return (unsigned(bytes[at]) << 8) | bytes[at + 1];
}

std::uint32_t read_be32(const Bytes& bytes, std::size_t at) {
  return (std::uint32_t(read_be16(bytes, at)) << 16) | read_be16(bytes, at + 2);
}

}  // namespace fur::cli::io
