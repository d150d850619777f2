// Files load_image, load_map and read_exr refuse, each with a message that
// names the file: missing, not images, misnamed, damaged, empty, too large.
// Several of these would make GEGL's own loaders hang or end the process.

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>

#include "fur/image.hpp"
#include "image_io.hpp"
#include "io_expectations.hpp"
#include "io_test_images.hpp"
#include "sample_files.hpp"

namespace fur::test {
namespace {

namespace fs = std::filesystem;

using LoadErrors = ScratchTest;

const std::string notes = "these are my notes, not a picture\n";

TEST_F(LoadErrors, MissingFileIsNamed) {
  const fs::path file = scratch.file("no such photo.png");
  EXPECT_ERROR_NAMING(cli::load_image(file), file);
  EXPECT_ERROR_NAMING(cli::load_map(file), file);
  EXPECT_ERROR_NAMING(cli::read_exr(file), file);
}

TEST_F(LoadErrors, FolderIsRefused) {
  EXPECT_ERROR_NAMING(cli::load_image(scratch.path()), scratch.path());
  const fs::path folder = scratch.file("looks_like.png");
  fs::create_directory(folder);
  EXPECT_ERROR_NAMING(cli::load_image(folder), folder);
}

TEST_F(LoadErrors, TextFileNamedAsAnImageSaysWhatItIsNot) {
  const fs::path png = scratch.file("notes.png");
  const fs::path jpeg = scratch.file("notes.jpg");  // jpg-load would end the process
  write_text(png, notes);
  write_text(jpeg, notes);
  EXPECT_ERROR_MENTIONING(cli::load_image(png), png.string(), "named .png", "not a PNG file");
  EXPECT_ERROR_MENTIONING(cli::load_image(jpeg), jpeg.string(), "named .jpg", "not a JPEG file");
}

TEST_F(LoadErrors, UnknownFormatIsRefusedListingTheFormatsRead) {
  const fs::path file = scratch.file("notes.xyz");
  write_text(file, notes);
  EXPECT_ERROR_MENTIONING(cli::load_image(file), file.string(), "PNG, JPEG, TIFF");
}

TEST_F(LoadErrors, PngDataNamedJpegIsRefused) {
  const fs::path png = scratch.file("photo.png");
  const fs::path misnamed = scratch.file("photo.jpg");
  write_sample(png, pattern(3), SampleFormat::png8);
  fs::copy_file(png, misnamed);
  EXPECT_ERROR_MENTIONING(cli::load_image(misnamed), misnamed.string(), "named .jpg",
                          "is a PNG file");
}

TEST_F(LoadErrors, EmptyFileIsRefused) {
  for (const char* name : {"empty.png", "empty.jpg", "empty.exr", "empty.tif", "empty.hdr",
                           "empty.pgm"}) {
    const fs::path file = scratch.file(name);
    write_text(file, "");
    EXPECT_ERROR_MENTIONING(cli::load_image(file), file.string(), "empty");
  }
}

// ppm-load reads grey and colour maps only.
TEST_F(LoadErrors, PbmBitmapIsRefused) {
  const fs::path file = scratch.file("bits.pbm");
  write_text(file, "P1\n2 2\n0 1\n1 0\n");
  EXPECT_ERROR_MENTIONING(cli::load_image(file), file.string(), "PBM bitmap");
}

std::uint32_t crc32(const std::string& bytes) {
  std::uint32_t crc = 0xffffffffu;
  for (unsigned char byte : bytes) {
    crc ^= byte;
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

std::string big_endian(std::uint32_t v) {
  return {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
}

std::string png_chunk(const std::string& type, const std::string& data) {
  const std::string body = type + data;
  return big_endian(static_cast<std::uint32_t>(data.size())) + body + big_endian(crc32(body));
}

// A PNG whose header claims width x height RGB pixels, with an empty IDAT.
std::string png_header(std::uint32_t width, std::uint32_t height) {
  const std::string rgb8{8, 2, 0, 0, 0};  // 8-bit RGB, no interlace
  return "\x89PNG\r\n\x1a\n" + png_chunk("IHDR", big_endian(width) + big_endian(height) + rgb8) +
         png_chunk("IDAT", "") + png_chunk("IEND", "");
}

TEST_F(LoadErrors, ZeroSizeImageIsRefused) {
  const fs::path pgm = scratch.file("nothing.pgm");
  const fs::path png = scratch.file("nothing.png");
  write_text(pgm, "P5\n0 0\n255\n");
  write_text(png, png_header(0, 7));
  EXPECT_ERROR_MENTIONING(cli::load_image(pgm), pgm.string(), "no pixels");
  EXPECT_ERROR_MENTIONING(cli::load_image(png), png.string(), "no pixels");
}

// png-load would loop forever on some of these.
TEST_F(LoadErrors, TruncatedPngIsRefusedAtEveryLength) {
  const fs::path whole = scratch.file("whole.png");
  write_sample(whole, pattern(3), SampleFormat::png8);
  for (double fraction : {0.01, 0.1, 0.9, 0.99}) {
    const fs::path cut = scratch.file("cut" + std::to_string(int(fraction * 100)) + ".png");
    write_truncated_copy(whole, cut, fraction);
    EXPECT_ERROR_NAMING(cli::load_image(cut), cut);
  }
}

// Whole in structure, damaged within: the pixel data's CRC and compressed
// stream no longer hold. libpng's complaint names the file; no crash.
TEST_F(LoadErrors, PngWithDamagedPixelDataIsRefused) {
  const fs::path file = scratch.file("damaged.png");
  write_sample(file, gradient(3), SampleFormat::png8);
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::size_t data = bytes.find("IDAT");
  ASSERT_NE(data, std::string::npos);
  for (std::size_t i = data + 8; i < data + 40 && i + 12 < bytes.size(); ++i) bytes[i] = static_cast<char>(~bytes[i]);
  write_text(file, bytes);
  EXPECT_ERROR_NAMING(cli::load_image(file), file);
}

// jpg-load would hang on these.
TEST_F(LoadErrors, TruncatedJpegIsRefusedAtEveryLength) {
  const fs::path whole = scratch.file("whole.jpg");
  write_sample(whole, gradient(3), SampleFormat::jpeg);
  for (double fraction : {0.001, 0.05, 0.3, 0.9, 0.995}) {
    const fs::path cut = scratch.file("cut" + std::to_string(int(fraction * 1000)) + ".jpg");
    write_truncated_copy(whole, cut, fraction);
    EXPECT_ERROR_NAMING(cli::load_image(cut), cut);
  }
}

// Refused from the header, before any memory is taken for the pixels.
#define EXPECT_TOO_LARGE(file, size)                                                  \
  EXPECT_ERROR_MENTIONING(cli::load_image(file), (file).string(), size,               \
                          std::to_string(fur::max_image_pixels))

TEST_F(LoadErrors, OverLimitPgmIsRefusedBeforeReading) {
  const fs::path file = scratch.file("huge.pgm");
  write_text(file, "P5\n100000 100000\n255\n");
  EXPECT_TOO_LARGE(file, "100000x100000");
}

TEST_F(LoadErrors, OverLimitPngIsRefusedBeforeReading) {
  const fs::path file = scratch.file("huge.png");
  write_text(file, png_header(100000, 100000));
  EXPECT_TOO_LARGE(file, "100000x100000");
}

TEST_F(LoadErrors, OverLimitRadianceHeaderIsRefusedBeforeReading) {
  const fs::path file = scratch.file("huge.hdr");
  write_text(file, "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 100000 +X 100000\n");
  EXPECT_TOO_LARGE(file, "100000x100000");
}

// A JPEG that is whole in structure (tables, frame, scan, end) but claims
// 65535 x 65535 pixels.
std::string huge_jpeg() {
  std::string jpeg = "\xFF\xD8";
  jpeg += "\xFF\xDB" + std::string{0, 67, 0} + std::string(64, '\x01');   // DQT
  jpeg += "\xFF\xC0" + std::string{0, 11, 8} + "\xFF\xFF\xFF\xFF" +       // SOF0
          std::string{1, 1, 0x11, 0};
  jpeg += "\xFF\xDA" + std::string{0, 8, 1, 1, 0, 0, 63, 0};             // SOS
  return jpeg + std::string("\x00\x00\xFF\xD9", 4);  // scan data, end of image
}

TEST_F(LoadErrors, OverLimitJpegIsRefusedBeforeReading) {
  const fs::path file = scratch.file("huge.jpg");
  write_text(file, huge_jpeg());
  EXPECT_TOO_LARGE(file, "65535x65535");
}

TEST_F(LoadErrors, ReadExrRefusesOtherFiles) {
  const fs::path file = scratch.file("not.exr");
  write_text(file, "not an EXR");
  EXPECT_ERROR_NAMING(cli::read_exr(file), file);
  const fs::path png = scratch.file("photo.png");
  write_sample(png, pattern(3), SampleFormat::png8);
  EXPECT_ERROR_NAMING(cli::read_exr(png), png);
}

}  // namespace
}  // namespace fur::test
