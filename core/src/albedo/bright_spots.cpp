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

// The distance from a set pixel, counted down a line and capped past `margin`:
// what a sweep carries from one pixel to the next.
int next_distance(int d, bool set, int margin) { return set ? 0 : std::min(d + 1, margin + 1); }

// `out` (all 0 before): 1 where a set pixel of `set` lies at most `margin`
// columns to the left or right. Right and then left along each row.
void grow_rows(const Pixels& set, int w, int h, int margin, Pixels& out) {
  for_each_row(h, [&](int y) {
    const std::size_t row = std::size_t(y) * w;
    int d = margin + 1;
    for (int x = 0; x < w; ++x) out[row + x] = (d = next_distance(d, set[row + x], margin)) <= margin;
    d = margin + 1;
    for (int x = w - 1; x >= 0; --x) out[row + x] |= (d = next_distance(d, set[row + x], margin)) <= margin;
  });
}

// The same for `margin` rows above or below: down and then up the columns,
// by strips (column by column, at 48 megapixels the grown spots took 1.7 s
// of CPU).
void grow_columns(const Pixels& set, int w, int h, int margin, Pixels& out) {
  for_each_column_strip(w, [&](int x0, int x1) {
    const int n = x1 - x0;
    std::vector<int> d(n, margin + 1);
    const auto sweep = [&](int y) {
      const std::size_t at = std::size_t(y) * w + x0;
      for (int k = 0; k < n; ++k) out[at + k] |= (d[k] = next_distance(d[k], set[at + k], margin)) <= margin;
    };
    for (int y = 0; y < h; ++y) sweep(y);
    std::fill(d.begin(), d.end(), margin + 1);
    for (int y = h - 1; y >= 0; --y) sweep(y);
  });
}

// Grows the set by `margin` pixels in every direction (a square), rows then columns.
Pixels grow(const Pixels& set, int w, int h, int margin) {
  Pixels rows(set.size(), 0), out(set.size(), 0);
  grow_rows(set, w, h, margin, rows);
  grow_columns(rows, w, h, margin, out);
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
