#pragma once
// Structure checks, for the loaders that cannot report a damaged file
// themselves: jpg-load hangs on a truncated JPEG and ends the whole process
// (libjpeg's default error handler calls exit()) on a file that is not one;
// png-load loops forever on a file that ends inside an ancillary chunk;
// ppm-load fills in missing pixels silently. Each check reads the size from
// the header and looks for every byte the pixels need. (tiff-load and
// exr-load report damage themselves, through g_warning; Radiance files are
// decoded by read_radiance, which checks them as it goes.)

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "file_format.hpp"
#include "fur/bulk_memory.hpp"

namespace fur::cli::io {

struct StructureCheck {
  std::uint64_t width = 0;
  std::uint64_t height = 0;
  std::string damage;  // why the file cannot be read; empty when it looks whole
};

// The check of `file` as `format`, for the formats that need one.
std::optional<StructureCheck> check_structure(FileFormat format,
                                              const std::filesystem::path& file);

// The checks of each format, on the whole file's bytes.
using Bytes = BulkVector<unsigned char>;
StructureCheck check_png(const Bytes& bytes);
StructureCheck check_jpeg(const Bytes& bytes);
StructureCheck check_pnm(const Bytes& bytes);

// Shared by the checks. read_bytes throws fur::Error naming the file.
Bytes read_bytes(const std::filesystem::path& file);
inline constexpr const char* truncated = "the file is truncated";
StructureCheck damaged(StructureCheck check, std::string why);
unsigned read_be16(const Bytes& bytes, std::size_t at);
std::uint32_t read_be32(const Bytes& bytes, std::size_t at);

}  // namespace fur::cli::io
