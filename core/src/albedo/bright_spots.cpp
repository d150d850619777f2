#include "albedo/bright_spots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "common/parallel.hpp"
#include "fur/bulk_memory.hpp"

namespace fur {
namespace {

// A flag a pixel, in bulk memory: at 12 megapixels each such plane is 12 MB,
// which in 4 KiB pages took as long to fault in as the pass over it.
using Pixels = BulkVector<std::uint8_t>;

// The pixels of `candidate` in regions (4-connected) of at most `largest`
// mask-weighted area, found by flood fill.
Pixels small_regions(const Pixels& candidate, const Image& mask, double largest) {
  const int w = mask.width, h = mask.height;
  Pixels keep(candidate.size(), 0), seen(candidate.size(), 0);
  BulkVector<std::size_t> region, stack;
  for (std::size_t start = 0; start < candidate.size(); ++start) {
    if (!candidate[start] || seen[start]) continue;
    region.clear();
    stack.assign(1, start);
    seen[start] = 1;
    double area = 0.0;
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      region.push_back(i);
      area += mask.pixels[i];
      const int x = static_cast<int>(i % w), y = static_cast<int>(i / w);
      const auto visit = [&](std::size_t j) {
        if (candidate[j] && !seen[j]) seen[j] = 1, stack.push_back(j);
      };
      if (x > 0) visit(i - 1);
      if (x + 1 < w) visit(i + 1);
      if (y > 0) visit(i - w);
      if (y + 1 < h) visit(i + w);
    }
    if (area <= largest)
      for (std::size_t i : region) keep[i] = 1;
  }
  return keep;
}

// Distance along a line to the nearest set value, capped at `cap`: one sweep
// each way.
void line_distance(const std::uint8_t* set, std::size_t stride, int n, int cap, std::vector<int>& out) {
  out.assign(n, cap);
  int d = cap;
  for (int i = 0; i < n; ++i) out[i] = d = set[i * stride] ? 0 : std::min(d + 1, cap);
  d = cap;
  for (int i = n - 1; i >= 0; --i) out[i] = std::min(out[i], d = set[i * stride] ? 0 : std::min(d + 1, cap));
}

// Grows the set by `margin` pixels in every direction (a square), rows then columns.
Pixels grow(const Pixels& set, int w, int h, int margin) {
  Pixels rows(set.size()), out(set.size());
  for_each_row(h, [&](int y) {
    std::vector<int> d;
    line_distance(&set[std::size_t(y) * w], 1, w, margin + 1, d);
    for (int x = 0; x < w; ++x) rows[std::size_t(y) * w + x] = d[x] <= margin;
  });
  tbb::parallel_for(0, w, [&](int x) {
    std::vector<int> d;
    line_distance(&rows[x], w, h, margin + 1, d);
    for (int y = 0; y < h; ++y) out[std::size_t(y) * w + x] = d[y] <= margin;
  });
  return out;
}

}  // namespace

Image find_bright_spots(const Image& excess, const Image& luminance, const Image& mask,
                        float highlight_start, int margin) {
  const std::size_t n = mask.pixel_count();
  double object_area = 0.0;
  Pixels far_brighter(n, 0), highlight(n, 0);
  const float log_brighter = std::log(kBrighter);
  for (std::size_t i = 0; i < n; ++i) {
    if (!(mask.pixels[i] > 0.0f)) continue;
    object_area += mask.pixels[i];
    far_brighter[i] = excess.pixels[i] >= log_brighter;
    highlight[i] = luminance.pixels[i] > highlight_start;
  }
  Pixels spots = small_regions(far_brighter, mask, kLargestShare * object_area);
  for (std::size_t i = 0; i < n; ++i) spots[i] |= highlight[i];
  if (margin > 0) spots = grow(spots, mask.width, mask.height, margin);
  Image out(mask.width, mask.height, 1);
  for (std::size_t i = 0; i < n; ++i) out.pixels[i] = spots[i] && mask.pixels[i] > 0.0f ? 1.0f : 0.0f;
  return out;
}

}  // namespace fur
