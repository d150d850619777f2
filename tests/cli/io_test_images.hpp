#pragma once
// The images the image I/O tests save and load, and the files they write by hand.

#include <array>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "fur/image.hpp"
#include "sample_files.hpp"

namespace fur::test {

inline constexpr int test_width = 37;
inline constexpr int test_height = 23;

// A smooth test_width x test_height gradient in [0,1] (linear light): red
// across, green down, blue along the diagonal; grey images get the mean.
// Alpha (4th channel) falls from left to right.
fur::Image gradient(int channels);

// The gradient with a few distinct pixels: black, white, pure primaries, and
// one on the sRGB curve's linear toe.
fur::Image pattern(int channels);

// High dynamic range: the pattern scaled beyond 1, with a hot pixel and
// (where the format can store it) a negative value.
fur::Image hdr_pattern(bool with_negative);

// What each format is tested with: what it can store, to its precision.
fur::Image image_for(SampleFormat format);

// The 3-channel colour load_image should return for `image`.
fur::Image expected_color(const fur::Image& image);

// Every pixel `value` (one entry per channel).
fur::Image solid(int width, int height, std::vector<float> value);

void set_pixel(fur::Image& image, int x, int y, std::array<float, 3> rgb);

// One Radiance pixel: three mantissas and their shared exponent.
using Rgbe = std::array<unsigned char, 4>;

// The linear value of one RGBE component: mantissa * 2^(exponent - 136).
float rgbe_value(const Rgbe& pixel, int channel);

// A Radiance HDR file of `pixels` (rows from the top, left to right) with
// run-length encoded scanlines, as most programs write them: each scanline
// starts 2, 2, width (high byte, low byte), then holds its R, G, B and E
// components one after the other, each as runs (128 + count, value) and
// literals (count, values). `bottom_up` writes the rows from the bottom
// ("+Y" in the resolution line) instead of from the top ("-Y").
std::string radiance_rle(int width, int height, const std::vector<Rgbe>& pixels,
                         bool bottom_up = false);

// `image` (RGB) as an OpenEXR file of luminance and chroma channels (Y, RY,
// BY, the chroma at half resolution), as OpenEXR's RGBA interface writes it.
void write_luminance_chroma_exr(const std::filesystem::path& file, const fur::Image& image);

// A PNG of GEGL's less usual kinds, written with libpng: `rows` holds each
// row's packed samples as PNG stores them (palette indices, or grey of
// `bits` bits, most significant first); `palette` RGB triples and `alpha`
// one per entry (tRNS) for a palette image; Adam7-interlaced or not.
struct RawPng {
  int width = 0, height = 0, bits = 8;
  bool palette_image = false, interlaced = false;
  std::vector<std::vector<unsigned char>> rows;
  std::vector<unsigned char> palette, alpha;
};
void write_raw_png(const std::filesystem::path& file, const RawPng& png);

// Writes `bytes` as the whole of `file`.
void write_text(const std::filesystem::path& file, const std::string& bytes);

// The names of the entries in `folder`.
std::set<std::string> names_in(const std::filesystem::path& folder);

}  // namespace fur::test
