#include "preview/quick_resolution.hpp"

#include <algorithm>
#include <cmath>

#include "common/parallel.hpp"
#include "fur/error.hpp"

namespace fur {

int quick_side(int side, int shorter_side) {
  return shorter_side < kMinHalfQuickSide ? side : std::max(1, static_cast<int>(std::lround(side * kQuickScale)));
}

namespace {

// Bilinear reads of a small picture at a larger one's pixel centres: pixel x's
// centre x + 0.5 lies at (x + 0.5) * small / large in the small picture,
// whose pixel i is centred at i + 0.5.
struct Enlarged {
  int x0, x1;
  float w;  // of x1
  static Enlarged at(int x, int large, int small) {
    const float f = std::clamp((x + 0.5f) * small / large - 0.5f, 0.0f, small - 1.0f);
    const int x0 = std::min(static_cast<int>(f), small - 1);
    return {x0, std::min(x0 + 1, small - 1), f - x0};
  }
};

template <typename Read>
float bilinear(const Enlarged& x, const Enlarged& y, Read&& read) {
  const float top = read(x.x0, y.x0) + x.w * (read(x.x1, y.x0) - read(x.x0, y.x0));
  const float bottom = read(x.x0, y.x1) + x.w * (read(x.x1, y.x1) - read(x.x0, y.x1));
  return top + y.w * (bottom - top);
}

}  // namespace

Image with_enlarged_change(const Image& full, const Image& small_before, const Image& small_after,
                           const Image& small_cover) {
  if (!small_before.same_size(small_after) || !small_before.same_size(small_cover) ||
      small_before.channels != full.channels || small_after.channels != full.channels ||
      small_cover.channels != 1 || small_before.empty())
    throw Error("preview: the quick pass's pictures differ in size or channels");
  Image out = full;
  const int sw = small_before.width, sh = small_before.height;
  for_each_row(full.height, [&](int y) {
    const Enlarged ey = Enlarged::at(y, full.height, sh);
    for (int x = 0; x < full.width; ++x) {
      const Enlarged ex = Enlarged::at(x, full.width, sw);
      const float cover = bilinear(ex, ey, [&](int px, int py) { return small_cover.at(px, py); });
      for (int c = 0; c < full.channels; ++c) {
        const float change = bilinear(ex, ey, [&](int px, int py) {
          return small_after.at(px, py, c) - small_before.at(px, py, c);
        });
        if (change == 0.0f && cover == 0.0f) continue;
        const float before = bilinear(ex, ey, [&](int px, int py) { return small_before.at(px, py, c); });
        // full + change - (full - before) * cover: the enlarged after over full's own detail.
        out.at(x, y, c) += change - (full.at(x, y, c) - before) * cover;
      }
    }
  });
  return out;
}

}  // namespace fur
