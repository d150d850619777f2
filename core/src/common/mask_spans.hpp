#pragma once
// Where a mask has pixels in each row: what the stages that work only on the
// object (the depth recovery's box, the growing's quads) scan first.

#include <vector>

#include "common/parallel.hpp"
#include "fur/image.hpp"

namespace fur {

// The pixels [begin, end) of a row from its first to its last pixel above 0
// (begin >= end: none).
struct RowSpan {
  int begin = 0, end = 0;
  bool empty() const { return begin >= end; }
};

// Per row of `mask` (1 channel), its span of pixels above 0.
inline std::vector<RowSpan> masked_row_spans(const Image& mask) {
  std::vector<RowSpan> rows(mask.height > 0 ? mask.height : 0);
  for_each_row(mask.height, [&](int y) {
    int begin = 0, end = mask.width;
    while (begin < mask.width && !(mask.at(begin, y) > 0.0f)) ++begin;
    while (end > begin && !(mask.at(end - 1, y) > 0.0f)) --end;
    rows[y] = {begin, end};
  });
  return rows;
}

}  // namespace fur
