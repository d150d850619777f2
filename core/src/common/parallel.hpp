#pragma once
// Row- and column-parallel loops over images. Each row, or strip of
// columns, is written by one task only, so the result does not depend on the
// thread count.

#include <algorithm>

#include <tbb/parallel_for.h>

namespace fur {

template <typename RowFunction>
void for_each_row(int height, RowFunction&& row_function) {
  tbb::parallel_for(tbb::blocked_range<int>(0, height), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y) row_function(y);
  });
}

// Passes down the columns, a strip of neighbouring columns [x0, x1) at a
// time: a strip is walked row after row, so each cache line read serves the
// whole strip. Column by column every value read lies on a cache line of its
// own. `width` counts what a row holds (pixels, or floats of interleaved
// channels).
inline constexpr int kColumnStrip = 256;

template <typename Index, typename StripFunction>
void for_each_column_strip(Index width, StripFunction&& strip_function) {
  const Index strips = (width + kColumnStrip - 1) / kColumnStrip;
  tbb::parallel_for(Index(0), strips, [&](Index strip) {
    const Index x0 = strip * kColumnStrip;
    strip_function(x0, std::min<Index>(width, x0 + kColumnStrip));
  });
}

}  // namespace fur
