#include "preview/encode_frame.hpp"

#include <cmath>

#include "common/parallel.hpp"
#include "fur/error.hpp"
#include "fur/srgb.hpp"

namespace fur {
namespace {

// 0..1 to 0..255, rounded; NaN and below 0 to 0, above 1 to 255.
std::uint8_t to_byte(float unit) {
  if (!(unit > 0.0f)) return 0;
  if (unit >= 1.0f) return 255;
  return static_cast<std::uint8_t>(std::lround(unit * 255.0f));
}

}  // namespace

std::vector<std::uint8_t> encode_srgb8(const Image& linear) {
  if (linear.channels != 3 && linear.channels != 4) throw Error("preview: a frame must be RGB or RGBA");
  std::vector<std::uint8_t> rgba(linear.pixel_count() * 4);
  const bool has_alpha = linear.channels == 4;
  for_each_row(linear.height, [&](int y) {
    const float* in = &linear.pixels[linear.index(0, y)];
    std::uint8_t* out = &rgba[std::size_t(y) * linear.width * 4];
    for (int x = 0; x < linear.width; ++x, in += linear.channels, out += 4) {
      for (int c = 0; c < 3; ++c) out[c] = to_byte(linear_to_srgb(in[c]));
      out[3] = has_alpha ? to_byte(in[3]) : 255;
    }
  });
  return rgba;
}

}  // namespace fur
