// cover_samples: which of a pixel's samples a straight ribbon piece covers.
// Its paths (AVX2, SSE2, lane by lane) must agree bit for bit, so that a
// render is the same on every machine, and each must cover what the
// definition says.

#include "render/piece_cover.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace fur {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

struct Samples {
  std::vector<float> x, y, floor;
};

// `count` samples spread over a 3 x 3 pixel square, padded with NaN lanes.
Samples random_samples(int count, std::mt19937& random) {
  std::uniform_real_distribution<float> at(0.0f, 3.0f), height(-1.0f, 1.0f);
  const int lanes = cover_padded(count);
  Samples s{std::vector<float>(lanes, kNaN), std::vector<float>(lanes, kNaN), std::vector<float>(lanes, kNaN)};
  for (int i = 0; i < count; ++i) s.x[i] = at(random), s.y[i] = at(random), s.floor[i] = height(random);
  return s;
}

PieceTest piece_from(glm::vec2 a, glm::vec2 b, float radius_a, float radius_b, float z_a, float z_b) {
  const glm::vec2 d = b - a;
  return {a, d, 1.0f / (d.x * d.x + d.y * d.y), radius_a, radius_b - radius_a, z_a, z_b - z_a};
}

TEST(PieceCover, CoversTheSamplesTheDefinitionSays) {
  // A piece along y = 1.5 from x = 0.5 to 2.5, radius 0.5, height 0.
  const PieceTest piece = piece_from({0.5f, 1.5f}, {2.5f, 1.5f}, 0.5f, 0.5f, 0.0f, 0.0f);
  // Inside at t = 0.25; outside across it; past its far end (t = 1 excluded);
  // inside but under the surface; exactly at its start (t = 0, included).
  Samples s{{1.0f, 1.0f, 2.5f, 1.5f, 0.5f, kNaN, kNaN, kNaN},
            {1.6f, 2.1f, 1.5f, 1.5f, 1.5f, kNaN, kNaN, kNaN},
            {-1.0f, -1.0f, -1.0f, 0.5f, -1.0f, kNaN, kNaN, kNaN}};
  for (CoverPath path : {CoverPath::portable, CoverPath::sse2, CoverPath::avx2}) {
    if (!cover_path_available(path)) continue;
    std::uint64_t words[1] = {};
    const PieceCover cover = cover_samples_on(path, piece, s.x.data(), s.y.data(), s.floor.data(), 8, words);
    EXPECT_EQ(words[0], 0b10001u) << static_cast<int>(path);
    EXPECT_EQ(cover.count, 2);
    EXPECT_FLOAT_EQ(cover.t_sum, 0.25f + 0.0f);
  }
}

TEST(PieceCover, EveryPathGivesTheSameBits) {
  if (!cover_path_available(CoverPath::sse2) && !cover_path_available(CoverPath::avx2))
    GTEST_SKIP() << "no vector path on this machine to compare with the lane-by-lane one";
  std::mt19937 random(11);
  std::uniform_real_distribution<float> at(0.0f, 3.0f), radius(0.05f, 1.5f), height(-1.0f, 1.0f);
  int compared = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int count = 1 + trial % 40;
    const Samples s = random_samples(count, random);
    const PieceTest piece = piece_from({at(random), at(random)}, {at(random), at(random)}, radius(random),
                                       radius(random), height(random), height(random));
    std::uint64_t expected_words[1] = {};
    const PieceCover expected = cover_samples_on(CoverPath::portable, piece, s.x.data(), s.y.data(), s.floor.data(),
                                                 cover_padded(count), expected_words);
    for (CoverPath path : {CoverPath::sse2, CoverPath::avx2}) {
      if (!cover_path_available(path)) continue;
      std::uint64_t words[1] = {};
      const PieceCover cover =
          cover_samples_on(path, piece, s.x.data(), s.y.data(), s.floor.data(), cover_padded(count), words);
      ASSERT_EQ(words[0], expected_words[0]) << "trial " << trial;
      ASSERT_EQ(cover.count, expected.count);
      ASSERT_EQ(cover.t_sum, expected.t_sum) << "the same float bits, trial " << trial;
      ++compared;
    }
  }
  EXPECT_GT(compared, 0);
}

}  // namespace
}  // namespace fur
