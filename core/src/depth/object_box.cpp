#include "depth/object_box.hpp"

#include <algorithm>
#include <cstring>
#include <vector>

#include "common/mask_spans.hpp"
#include "common/parallel.hpp"

namespace fur {

PixelRect object_box(const Image& mask, int margin) {
  const std::vector<RowSpan> rows = masked_row_spans(mask);
  PixelRect box{mask.width, mask.height, 0, 0};
  for (int y = 0; y < mask.height; ++y) {
    if (rows[y].empty()) continue;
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
