#pragma once
// Image files in and out for the command-line tool, the format found from
// the file's content. PNG goes through libpng, OpenEXR through the OpenEXR
// library (GEGL's loader only for files of other channels), Radiance HDR
// through our own decoder (io/radiance.hpp), JPEG, TIFF and PNM through
// GEGL's loaders; GEGL starts only when a file needs it. GEGL, babl and the
// libraries stay inside cli/io/: callers see only fur::Image.
//
// Colour rule for reading: integer files (8, 16 bit) hold sRGB-encoded values
// and are decoded to linear light; float and half files (EXR, HDR, float TIFF)
// are taken as linear already. This ignores how a loader labels its buffer.
//
// The file functions throw fur::Error with a message for the user that names
// the file; used on a file for GEGL without a live GeglSession they throw
// std::logic_error.

#include <cstddef>
#include <filesystem>
#include <string>

#include "fur/image.hpp"
#include "fur/srgb.hpp"

namespace fur::cli {

// GEGL for the life of the process: make one in main (and one per test
// program) before any other call here. GEGL is started the first time a file
// needs it and stopped with the outermost session (nested sessions are
// allowed), because GEGL cannot be started twice.
class GeglSession {
 public:
  GeglSession();
  ~GeglSession();
  GeglSession(const GeglSession&) = delete;
  GeglSession& operator=(const GeglSession&) = delete;
};

struct LoadedImage {
  fur::Image color;                  // 3 channels, linear light
  fur::Image alpha;                  // 1 channel, or empty when the file has none
  bool floating_point = false;       // the file stores float or half (HDR) values
  std::string description;           // e.g. "256x256 8-bit RGB PNG"
  std::size_t nonfinite_pixels = 0;  // NaN/Inf pixels that were replaced
};

// A photo or colour image. Grey files give 3 equal channels. NaN and -Inf
// become 0, +Inf the largest finite value of its channel; negative values stay.
LoadedImage load_image(const std::filesystem::path& file);

// A grey map (mask, density, length): 1 channel of the stored values scaled to
// [0,1] (u8/255, u16/65535, float as is), not linearised. Colour files are
// reduced with Rec.709 luminance weights of the stored values; alpha is ignored.
// NaN becomes 0, everything is clamped to [0,1].
fur::Image load_map(const std::filesystem::path& file);

// A painted vector map (the direction map): 3 channels of the stored values
// scaled to [0,1] like load_map, not linearised, so that a painted mid-grey
// reads as 0.5. Grey files give 3 equal channels.
fur::Image load_direction_map(const std::filesystem::path& file);

// The 3-channel linear colour of load_image (colour maps, backgrounds).
fur::Image load_color_map(const std::filesystem::path& file);

// How save_png turns float values into file values.
enum class Encoding {
  srgb,  // values are linear light: clamped to [0,1] and sRGB-encoded (alpha stays linear)
  raw,   // values are written as they are, clamped to [0,1] (normal maps, masks)
};

// Saves are atomic: a temporary file in the same folder is renamed over the
// target, so a failed save leaves no file (and keeps an older one intact).

// 1 (grey), 3 (RGB) or 4 (RGBA) channels; bits is 8 or 16.
void save_png(const std::filesystem::path& file, const fur::Image& image, Encoding encoding,
              int bits = 8);

// 32-bit float OpenEXR, ZIP-compressed: 1 channel -> "Y", 3 -> "R","G","B",
// 4 -> "R","G","B","A". Values are written unchanged.
void save_exr(const std::filesystem::path& file, const fur::Image& image);

// Reads back what save_exr writes (channels Y, RGB or RGBA, as floats).
fur::Image read_exr(const std::filesystem::path& file);

// An HDR photo tone-mapped into [0, 1] (linear light) for a background, by
// the global operator of Reinhard and Devlin 2005 (io/tone_map.cpp).
fur::Image tone_map(const fur::Image& hdr);

// The sRGB transfer curve (IEC 61966-2-1), the one the files use: the
// core's, shared with the GIMP plug-in.
using fur::linear_to_srgb;
using fur::srgb_to_linear;

}  // namespace fur::cli
