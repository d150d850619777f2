// The bilateral grid against a brute-force bilateral filter (eqs. 4.11, 4.12).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <tbb/global_control.h>

#include "depth/bilateral_grid.hpp"
#include "fur/settings.hpp"

namespace fur {
namespace {

// A smooth shading ramp, a strong edge and fine texture: what the filter must
// tell apart (keep the edge, remove the texture).
Image textured_image(int size) {
  Image img(size, size, 1);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      uint32_t h = (x * 2654435761u) ^ (y * 40503u);
      h ^= h >> 15;
      float texture = 0.06f * ((h & 255) / 127.5f - 1.0f) + 0.04f * std::sin(0.9f * x) * std::sin(1.3f * y);
      float shading = 0.2f + 0.3f * x / size;
      float edge = (x - size / 2) * (x - size / 2) + (y - size / 2) * (y - size / 2) < size * size / 9 ? 0.35f : 0.0f;
      img.at(x, y) = shading + edge + texture;
    }
  return img;
}

// Eq. 4.11 and 4.12 summed over the whole 4-sigma neighbourhood.
Image brute_force_bilateral(const Image& v, const Image& w, float sigma_s, float sigma_r) {
  Image out(v.width, v.height, 1);
  const int radius = static_cast<int>(std::ceil(4 * sigma_s));
  for (int y = 0; y < v.height; ++y)
    for (int x = 0; x < v.width; ++x) {
      double sum = 0, norm = 0;
      for (int qy = std::max(0, y - radius); qy <= std::min(v.height - 1, y + radius); ++qy)
        for (int qx = std::max(0, x - radius); qx <= std::min(v.width - 1, x + radius); ++qx) {
          double ds = (qx - x) * (qx - x) + (qy - y) * (qy - y);
          double dr = v.at(qx, qy) - v.at(x, y);
          double k = w.at(qx, qy) * std::exp(-0.5 * ds / (sigma_s * sigma_s) - 0.5 * dr * dr / (sigma_r * sigma_r));
          sum += k * v.at(qx, qy);
          norm += k;
        }
      out.at(x, y) = static_cast<float>(norm > 0 ? sum / norm : v.at(x, y));
    }
  return out;
}

double mean_absolute_difference(const Image& a, const Image& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) sum += std::abs(a.pixels[i] - b.pixels[i]);
  return sum / a.pixels.size();
}

TEST(BilateralGrid, MatchesBruteForceAtTheDefaultKernels) {
  const int size = 128;
  const DepthSettings defaults;
  const float sigma_s = defaults.spat_kernel * size, sigma_r = defaults.int_kernel;
  Image img = textured_image(size), weights(size, size, 1, 1.0f);
  Image grid = bilateral_grid_filter(img, weights, sigma_s, sigma_r);
  Image exact = brute_force_bilateral(img, weights, sigma_s, sigma_r);
  float lo = *std::min_element(img.pixels.begin(), img.pixels.end());
  float hi = *std::max_element(img.pixels.begin(), img.pixels.end());
  double error = mean_absolute_difference(grid, exact) / (hi - lo);
  std::printf("bilateral grid vs brute force: mean absolute error %.3f%% of the range\n", 100 * error);
  EXPECT_LT(error, 0.02);
  // And it did filter: the texture is mostly gone.
  EXPECT_GT(mean_absolute_difference(img, exact), 3 * mean_absolute_difference(grid, exact));
}

TEST(BilateralGrid, MatchesBruteForceWithASharperRangeKernel) {
  const int size = 96;
  Image img = textured_image(size), weights(size, size, 1, 1.0f);
  Image grid = bilateral_grid_filter(img, weights, 4.0f, 0.1f);
  Image exact = brute_force_bilateral(img, weights, 4.0f, 0.1f);
  EXPECT_LT(mean_absolute_difference(grid, exact) / 0.8, 0.02);
}

TEST(BilateralGrid, KeepsAStrongEdge) {
  Image img(64, 64, 1), weights(64, 64, 1, 1.0f);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) img.at(x, y) = x < 32 ? 0.1f : 0.9f;
  Image out = bilateral_grid_filter(img, weights, 6.0f, 0.1f);
  EXPECT_NEAR(out.at(30, 32), 0.1f, 0.02f);
  EXPECT_NEAR(out.at(33, 32), 0.9f, 0.02f);
}

TEST(BilateralGrid, IgnoresPixelsOfZeroWeight) {
  Image img(64, 64, 1, 0.5f), weights(64, 64, 1, 1.0f);
  for (int y = 0; y < 64; ++y)
    for (int x = 40; x < 64; ++x) img.at(x, y) = 0.55f, weights.at(x, y) = 0.0f;
  Image out = bilateral_grid_filter(img, weights, 8.0f, 0.5f);
  for (int x = 0; x < 40; ++x) ASSERT_NEAR(out.at(x, 32), 0.5f, 1e-5f);
}

// recover_depth filters only the mask's bounding box: given where the crop
// sits, the grid's cells are the frame's and the result is the frame's, bit
// for bit. The crop's corner (37, 23) is deliberately not on a cell boundary
// (cells of 2.5 pixels).
TEST(BilateralGrid, ACropOfEveryWeightedPixelFiltersAsTheFrame) {
  const Image img = textured_image(160);
  Image weights(160, 160, 1, 0.0f);
  for (int y = 30; y < 120; ++y)
    for (int x = 45; x < 140; ++x) weights.at(x, y) = (x + y) % 7 == 0 ? 0.5f : 1.0f;
  const Image frame = bilateral_grid_filter(img, weights, 5.0f, 0.2f);
  const int x0 = 37, y0 = 23, w = 110, h = 105;
  Image crop_values(w, h, 1), crop_weights(w, h, 1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      crop_values.at(x, y) = img.at(x0 + x, y0 + y);
      crop_weights.at(x, y) = weights.at(x0 + x, y0 + y);
    }
  const Image crop = bilateral_grid_filter(crop_values, crop_weights, 5.0f, 0.2f, x0, y0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) ASSERT_EQ(crop.at(x, y), frame.at(x0 + x, y0 + y)) << x << ", " << y;
  // Without its position the crop's cells fall elsewhere: a different (if close) result.
  const Image anchored_at_crop = bilateral_grid_filter(crop_values, crop_weights, 5.0f, 0.2f);
  EXPECT_NE(anchored_at_crop.pixels, crop.pixels);
}

TEST(BilateralGrid, SameResultWithOneAndTwoThreads) {
  Image img = textured_image(200), weights(200, 200, 1, 1.0f);
  auto run = [&](int threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    return bilateral_grid_filter(img, weights, 5.0f, 0.2f).pixels;
  };
  EXPECT_EQ(run(1), run(2));
}

}  // namespace
}  // namespace fur
