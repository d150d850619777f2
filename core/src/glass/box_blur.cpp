#include "glass/box_blur.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <tbb/parallel_for.h>

#include "common/parallel.hpp"

namespace fur {
namespace {

// One box of radius r along a line of n values `stride` apart, edges repeated.
void box_line(float* line, int n, std::size_t stride, int r, std::vector<float>& copy) {
  copy.resize(n);
  for (int i = 0; i < n; ++i) copy[i] = line[i * stride];
  const auto at = [&](int i) { return copy[std::clamp(i, 0, n - 1)]; };
  double sum = 0.0;
  for (int i = -r; i <= r; ++i) sum += at(i);
  const double scale = 1.0 / (2 * r + 1);
  for (int i = 0; i < n; ++i) {
    line[i * stride] = static_cast<float>(sum * scale);
    sum += at(i + r + 1) - at(i - r);
  }
}

// box_line down every column, a strip of neighbouring columns at a time and
// a row of the strip after another: the same sums in the same order, read
// along rows. Column by column, every value read was on a cache line of its
// own (box_line, rows and columns, was 0.3 s of CPU in a profile of
// `fur render` on a 1024 x 1024 photo).
void box_columns(Image& image, int r) {
  const std::size_t row = static_cast<std::size_t>(image.channels) * image.width;
  const int n = image.height;
  for_each_column_strip(row, [&](std::size_t x0, std::size_t x1) {
    const std::size_t w = x1 - x0;
    std::vector<float> copy(w * n);
    for (int y = 0; y < n; ++y) std::copy_n(&image.pixels[y * row + x0], w, &copy[y * w]);
    const auto at = [&](int y) { return &copy[std::clamp(y, 0, n - 1) * w]; };
    std::vector<double> sum(w, 0.0);
    for (int i = -r; i <= r; ++i)
      for (std::size_t k = 0; k < w; ++k) sum[k] += at(i)[k];
    const double scale = 1.0 / (2 * r + 1);
    for (int y = 0; y < n; ++y) {
      float* out = &image.pixels[y * row + x0];
      const float *in = at(y + r + 1), *out_of_box = at(y - r);
      for (std::size_t k = 0; k < w; ++k) {
        out[k] = static_cast<float>(sum[k] * scale);
        sum[k] += in[k] - out_of_box[k];
      }
    }
  });
}

void box_pass(Image& image, int r) {
  const std::size_t channels = image.channels, row = channels * image.width;
  tbb::parallel_for(0, image.height * image.channels, [&](int k) {  // rows
    std::vector<float> copy;
    box_line(&image.pixels[(k / channels) * row + k % channels], image.width, channels, r, copy);
  });
  box_columns(image, r);
}

}  // namespace

void gaussian_blur(Image& image, float sigma) {
  if (!(sigma > 0.0f) || image.empty()) return;
  // Three boxes of width w have the variance of a Gaussian with
  // sigma^2 = 3 (w^2 - 1) / 12 (Wells 1986).
  const int r = std::max(1, static_cast<int>(std::lround((std::sqrt(4.0f * sigma * sigma + 1.0f) - 1.0f) / 2.0f)));
  for (int pass = 0; pass < 3; ++pass) box_pass(image, r);
}

}  // namespace fur
