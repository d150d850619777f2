#pragma once
// Reading the values a file stores, through the GEGL loader for its format.

#include <babl/babl.h>

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "file_format.hpp"
#include "fur/image.hpp"

namespace fur::cli::io {

// How a loader's buffer stores its pixels, and the float format that reads
// those stored values back unchanged (used for float data and unusual
// layouts; plain integer grey and RGB samples are read as stored and scaled
// by our own code).
struct StoredLayout {
  bool grey = false;
  bool alpha = false;
  bool integer = false;  // u8/u16/u32: sRGB-encoded by our rule
  std::string type;      // babl's type name: "u8", "half", ...
  const Babl* read_format = nullptr;
  // The largest code of 8- and 16-bit samples read as stored (255, 65535): a
  // value is then exactly code / code_top. 0 for values babl converted.
  unsigned code_top = 0;
};

// A file's pixels as stored: grey files as (Y, A) pairs, others as (R, G, B, A),
// scaled to float (u8/255, u16/65535), alpha 1 where the file has none.
struct StoredPixels {
  int width = 0;
  int height = 0;
  FileFormat format = FileFormat::png;
  StoredLayout layout;
  PixelBuffer values;

  int stride() const { return layout.grey ? 2 : 4; }
  std::size_t pixel_count() const { return static_cast<std::size_t>(width) * height; }
};

// Integer samples (`components` a pixel, grey or RGB then alpha as
// `stored.layout` says) as StoredPixels holds them: code / top, alpha 1 where
// there is none; code_top set for 8- and 16-bit samples. stored's size and
// layout are set already.
template <typename Sample>
void store_codes(const Sample* samples, int components, StoredPixels& stored);

// Throws fur::Error naming the file when it cannot be read whole.
StoredPixels read_stored(const std::filesystem::path& file);

// An OpenEXR file of plain R, G, B or Y channels (and A), half or float, or
// of luminance and chroma, read by the OpenEXR library (io/exr_file.cpp);
// nothing for other OpenEXR files, which GEGL's loader reads. Plain files
// give the values that loader gives, in under a third of the time (0.07 against
// 0.25 s for a 1-megapixel photo); luminance and chroma it cannot read.
std::optional<StoredPixels> read_openexr(const std::filesystem::path& file);

}  // namespace fur::cli::io
