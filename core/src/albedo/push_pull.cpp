#include "albedo/push_pull.hpp"

#include <algorithm>
#include <vector>

#include "common/parallel.hpp"
#include "common/sample.hpp"

namespace fur {
namespace {

// One level of the pyramid: colours (not premultiplied) and how much of each
// pixel is known, in [0, 1].
struct Level {
  Image color;
  Image weight;
};

// Push: each coarse pixel is the weighted mean of its (up to) four children,
// known as far as their weights add up, at most fully.
Level half(const Level& fine) {
  const int w = (fine.color.width + 1) / 2, h = (fine.color.height + 1) / 2, channels = fine.color.channels;
  Level coarse{Image(w, h, channels), Image(w, h, 1)};
  for_each_row(h, [&](int y) {
    std::vector<double> sum(channels);
    for (int x = 0; x < w; ++x) {
      std::fill(sum.begin(), sum.end(), 0.0);
      double weight = 0.0;
      for (int fy = 2 * y; fy < std::min(2 * y + 2, fine.color.height); ++fy)
        for (int fx = 2 * x; fx < std::min(2 * x + 2, fine.color.width); ++fx) {
          const float k = fine.weight.at(fx, fy);
          weight += k;
          for (int c = 0; c < channels; ++c) sum[c] += k * fine.color.at(fx, fy, c);
        }
      coarse.weight.at(x, y) = static_cast<float>(std::min(weight, 1.0));
      for (int c = 0; c < channels; ++c)
        coarse.color.at(x, y, c) = weight > 0.0 ? static_cast<float>(sum[c] / weight) : 0.0f;
    }
  });
  return coarse;
}

// Pull: the fine level keeps its known share and takes the rest from the
// filled coarse level, read bilinearly so that the fill has no blocks.
void fill_from(Level& fine, const Image& coarse) {
  for_each_row(fine.color.height, [&](int y) {
    for (int x = 0; x < fine.color.width; ++x) {
      const float known = std::clamp(fine.weight.at(x, y), 0.0f, 1.0f);
      if (known >= 1.0f) continue;  // keeps its colour: the coarse level's share is 0
      // Fine pixel centre (x + 0.5) is coarse world position (x + 0.5) / 2.
      const float cx = (x + 0.5f) * 0.5f, cy = (y + 0.5f) * 0.5f;
      for (int c = 0; c < fine.color.channels; ++c)
        fine.color.at(x, y, c) = known * fine.color.at(x, y, c) +
                                 (1.0f - known) * sample_bilinear(coarse, cx, cy, c);
    }
  });
}

}  // namespace

// The image and the weights by value: the finest level is filled in place
// (at 12 megapixels a copy of each is 200 MB of fresh memory).
Image push_pull_fill(Image image, Image weights) {
  for (float& w : weights.pixels) w = std::clamp(w, 0.0f, 1.0f);
  std::vector<Level> pyramid;
  pyramid.push_back({std::move(image), std::move(weights)});
  while (pyramid.back().color.width > 1 || pyramid.back().color.height > 1)
    pyramid.push_back(half(pyramid.back()));
  if (!(pyramid.back().weight.pixels[0] > 0.0f)) return std::move(pyramid[0].color);  // nothing known anywhere
  for (std::size_t l = pyramid.size() - 1; l-- > 0;) fill_from(pyramid[l], pyramid[l + 1].color);
  return std::move(pyramid[0].color);
}

}  // namespace fur
