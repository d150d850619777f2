#include "depth/luminance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/parallel.hpp"

namespace fur {

Image luminance(const Image& rgb) { return luminance(rgb, {0, 0, rgb.width, rgb.height}); }

Image luminance(const Image& rgb, const PixelRect& box) {
  Image lum(box.width(), box.height(), 1);
  for_each_row(box.height(), [&](int y) {
    for (int x = 0; x < box.width(); ++x) {
      const int fx = box.x0 + x, fy = box.y0 + y;
      const float l = rec709_luminance(rgb.at(fx, fy, 0), rgb.at(fx, fy, 1), rgb.at(fx, fy, 2));
      lum.at(x, y) = std::isfinite(l) && l > 0.0f ? l : 0.0f;
    }
  });
  return lum;
}

ValueRange masked_range(const Image& plane, const Image& mask) {
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < plane.pixels.size(); ++i) {
    if (mask.pixels[i] <= 0.0f) continue;
    lo = std::min(lo, plane.pixels[i]);
    hi = std::max(hi, plane.pixels[i]);
  }
  if (lo > hi) return {};
  return {lo, hi};
}

}  // namespace fur
