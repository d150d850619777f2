#pragma once
// PNG files through libpng (io/png_file.cpp).

#include <filesystem>

#include "stored_pixels.hpp"
#include "structure_check.hpp"

namespace fur::cli::io {

// The samples of the PNG `file`, whose bytes are `bytes`, as it stores them
// (grey or RGB, with alpha if it has one, palettes expanded to RGB):
// StoredPixels of u8 or u16 codes. Throws fur::Error naming the file when
// libpng cannot read it whole.
StoredPixels read_png(const std::filesystem::path& file, const Bytes& bytes);

// Samples of 8 or 16 bits (in this machine's byte order), 1 (grey) to 4 (RGBA)
// channels interleaved, rows top to bottom.
struct PngImage {
  const unsigned char* samples = nullptr;
  int width = 0, height = 0, channels = 0, bits = 8;
};

// Writes `image` to `file`; errors name `shown_as` (the file the user asked for).
void write_png(const std::filesystem::path& file, const std::filesystem::path& shown_as, const PngImage& image);

}  // namespace fur::cli::io
