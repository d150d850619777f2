// tone_map: Reinhard and Devlin's global operator, checked against values
// worked out by hand, and the same bytes whatever the threads.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>

#include <tbb/global_control.h>

#include "fur/image.hpp"
#include "image_io.hpp"

namespace fur::test {
namespace {

fur::Image grey_row(std::initializer_list<float> values) {
  fur::Image image(static_cast<int>(values.size()), 1, 3);
  int x = 0;
  for (float v : values) {
    for (int c = 0; c < 3; ++c) image.at(x, 0, c) = v;
    ++x;
  }
  return image;
}

// Grey luminances 1, 2, 4: log-average (ln 1 + ln 2 + ln 4) / 3 = ln 2 (up
// to the 2.3e-5 that keeps black's logarithm finite), so the key is
// (ln 4 - ln 2) / (ln 4 - ln 1) = 0.5 and the contrast m = 0.3 + 0.7 * 0.5^1.4
// = 0.56525. The responses Y / (Y + Y^m) are 0.5, 0.57477 and 0.64627, which
// stretched to [0, 1] give 0, 0.51118 and 1.
TEST(ToneMap, FollowsTheOperatorWorkedByHand) {
  const fur::Image mapped = cli::tone_map(grey_row({1.0f, 2.0f, 4.0f}));
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(mapped.at(0, 0, c), 0.0f, 1e-6f);
    EXPECT_NEAR(mapped.at(1, 0, c), 0.51118f, 2e-4f);
    EXPECT_NEAR(mapped.at(2, 0, c), 1.0f, 1e-6f);
  }
}

// Each channel is compressed alike for its pixel's luminance, so a colour
// keeps the order of its channels; black stays black; nothing leaves [0, 1].
TEST(ToneMap, KeepsEachPixelsHueOrderAndStaysInTheUnitRange) {
  fur::Image hdr = grey_row({0.0f, 0.5f, 20.0f, 300.0f});
  hdr.at(1, 0, 0) = 3.0f, hdr.at(1, 0, 1) = 1.0f, hdr.at(1, 0, 2) = 0.25f;
  const fur::Image mapped = cli::tone_map(hdr);
  EXPECT_GT(mapped.at(1, 0, 0), mapped.at(1, 0, 1));
  EXPECT_GT(mapped.at(1, 0, 1), mapped.at(1, 0, 2));
  for (int c = 0; c < 3; ++c) EXPECT_EQ(mapped.at(0, 0, c), 0.0f);
  for (float v : mapped.pixels) {
    EXPECT_GE(v, 0.0f);
    EXPECT_LE(v, 1.0f);
  }
  EXPECT_LT(mapped.at(2, 0, 0), mapped.at(3, 0, 0));  // brighter stays brighter
}

TEST(ToneMap, BlackAndNotANumberGiveBlack) {
  constexpr float nan = std::numeric_limits<float>::quiet_NaN();
  for (const fur::Image& hdr : {grey_row({0.0f, 0.0f}), grey_row({nan, 0.0f}), grey_row({nan, 2.0f, 5.0f})}) {
    const fur::Image mapped = cli::tone_map(hdr);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(mapped.at(0, 0, c), 0.0f);
    for (float v : mapped.pixels) EXPECT_TRUE(std::isfinite(v));
  }
}

TEST(ToneMap, GivesTheSameBytesWithOneAndTwoThreads) {
  fur::Image hdr(301, 207, 3);
  std::uint32_t state = 12345;
  for (float& v : hdr.pixels) {
    state = state * 1664525u + 1013904223u;
    v = std::exp(12.0f * (state >> 8) / float(1u << 24) - 6.0f);  // e^-6 .. e^6
  }
  fur::Image one, two;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = cli::tone_map(hdr);
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    two = cli::tone_map(hdr);
  }
  ASSERT_EQ(one.pixels.size(), two.pixels.size());
  EXPECT_TRUE(std::equal(one.pixels.begin(), one.pixels.end(), two.pixels.begin()));
}

}  // namespace
}  // namespace fur::test
