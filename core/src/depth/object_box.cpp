#include "depth/object_box.hpp"

#include <algorithm>
#include <cstring>
#include <vector>

#include "common/parallel.hpp"

namespace fur {

PixelRect object_box(const Image& mask, int margin) {
  // Per row, the first pixel inside and one past the last; rows are
  // independent, then combined in order.
  struct Span {
    int begin, end;
  };
  std::vector<Span> rows(std::max(mask.height, 0));
  for_each_row(mask.height, [&](int y) {
    int begin = 0, end = mask.width;
    while (begin < mask.width && !(mask.at(begin, y) > 0.0f)) ++begin;
    while (end > begin && !(mask.at(end - 1, y) > 0.0f)) --end;
    rows[y] = {begin, end};
  });
  PixelRect box{mask.width, mask.height, 0, 0};
  for (int y = 0; y < mask.height; ++y) {
    if (rows[y].begin >= rows[y].end) continue;
    box = {std::min(box.x0, rows[y].begin), std::min(box.y0, y), std::max(box.x1, rows[y].end),
           std::max(box.y1, y + 1)};
  }
  if (box.empty()) return {};
  return {std::max(box.x0 - margin, 0), std::max(box.y0 - margin, 0), std::min(box.x1 + margin, mask.width),
          std::min(box.y1 + margin, mask.height)};
}

Image crop(const Image& image, const PixelRect& box) {
  Image out(box.width(), box.height(), image.channels);
  const std::size_t row_floats = std::size_t(box.width()) * image.channels;
  for_each_row(box.height(), [&](int y) {
    std::memcpy(&out.at(0, y), image.pixels.data() + image.index(box.x0, box.y0 + y), row_floats * sizeof(float));
  });
  return out;
}

}  // namespace fur
