// TileBins: every visible strand segment in every tile its screen bounds
// overlap and in no other, in increasing index, the same on any thread count.

#include "render/tile_bins.hpp"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cstdint>
#include <random>
#include <set>
#include <vector>

#include "hand_strands.hpp"
#include "render/strand_ribbons.hpp"

namespace fur {
namespace {

constexpr int kTile = TileBins::kTileSize;

// Per tile (row after row), its segments in the order the bins give.
std::vector<std::vector<std::uint32_t>> bins_of(const TileBins& bins) {
  std::vector<std::vector<std::uint32_t>> all;
  for (int ty = 0; ty < bins.tiles_y(); ++ty)
    for (int tx = 0; tx < bins.tiles_x(); ++tx) {
      const auto segments = bins.segments(tx, ty);
      all.emplace_back(segments.begin(), segments.end());
    }
  return all;
}

// Random strands over and around a width x height image, some transparent.
Strands random_strands(int count, int width, int height, std::uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> x(-40.0f, width + 40.0f), y(-40.0f, height + 40.0f), z(0.0f, 50.0f),
      step(-20.0f, 20.0f);
  Strands strands;
  for (int s = 0; s < count; ++s) {
    std::vector<glm::vec3> path{{x(random), y(random), z(random)}};
    for (int j = 0; j < 3; ++j) path.push_back(path.back() + glm::vec3(step(random), step(random), 0.5f * step(random)));
    add_strand(strands, path, 1.0f, s % 7 == 0 ? 0.0f : 0.6f);
  }
  return strands;
}

TEST(TileBins, OneSegmentByHand) {
  // One segment from (5, 40) to (20, 40): its control points run from the
  // phantom at x = -10 to the one at 35, widened by the radius 1, so it
  // reaches x -11..36, y 39..41: tiles (0, 1) and (1, 1) of a 96 x 96 image.
  const Strands strands = strands_from({{{5, 40, 3}, {20, 40, 3}}}, 1.0f, 1.0f);
  const BulkVector<glm::vec3> radiance(strands.points.size(), glm::vec3(1.0f));
  const StrandRibbons ribbons(strands, radiance, 0.0f);
  const TileBins bins(ribbons, 96, 96);
  ASSERT_EQ(bins.tiles_x(), 3);
  ASSERT_EQ(bins.tiles_y(), 3);
  for (int ty = 0; ty < 3; ++ty)
    for (int tx = 0; tx < 3; ++tx) {
      const bool reached = ty == 1 && tx <= 1;
      EXPECT_EQ(bins.segments(tx, ty).size(), reached ? 1u : 0u) << tx << ", " << ty;
    }
}

TEST(TileBins, PartialTilesAtTheImageEdge) {
  const Strands strands = strands_from({{{90, 70, 0}, {99, 70, 0}}}, 0.5f, 1.0f);
  const BulkVector<glm::vec3> radiance(strands.points.size(), glm::vec3(1.0f));
  const StrandRibbons ribbons(strands, radiance, 0.0f);
  const TileBins bins(ribbons, 100, 71);  // 4 x 3 tiles, the last ones partial
  ASSERT_EQ(bins.tiles_x(), 4);
  ASSERT_EQ(bins.tiles_y(), 3);
  EXPECT_EQ(bins.segments(3, 2).size(), 1u);  // x 80.5..108.5 clipped to the last column
  EXPECT_EQ(bins.segments(2, 2).size(), 1u);
  EXPECT_EQ(bins.segments(1, 2).size(), 0u);
}

// Every visible segment in exactly the tiles its bounds overlap, each tile
// in increasing index (the order the strands are stored in).
TEST(TileBins, EverySegmentInEveryTileItOverlapsInIndexOrder) {
  const int width = 300, height = 200;
  const Strands strands = random_strands(2000, width, height, 11);
  const BulkVector<glm::vec3> radiance(strands.points.size(), glm::vec3(1.0f));
  const StrandRibbons ribbons(strands, radiance, 0.5f);
  const TileBins bins(ribbons, width, height);
  ASSERT_EQ(bins.tiles_x(), (width + kTile - 1) / kTile);
  ASSERT_EQ(bins.tiles_y(), (height + kTile - 1) / kTile);

  std::size_t placed = 0, visible = 0;
  for (int ty = 0; ty < bins.tiles_y(); ++ty)
    for (int tx = 0; tx < bins.tiles_x(); ++tx) {
      // The tile covers [tx * 32, (tx + 1) * 32) x [ty * 32, (ty + 1) * 32).
      std::set<std::uint32_t> expected;
      for (std::size_t s = 0; s < ribbons.segment_count(); ++s) {
        const ScreenBounds b = ribbons.bounds(s);
        if (ribbons.visible(s) && b.x1 >= tx * kTile && b.x0 < (tx + 1) * kTile && b.y1 >= ty * kTile &&
            b.y0 < (ty + 1) * kTile)
          expected.insert(static_cast<std::uint32_t>(s));
      }
      const auto got = bins.segments(tx, ty);
      EXPECT_EQ(std::set<std::uint32_t>(got.begin(), got.end()), expected) << "tile " << tx << ", " << ty;
      EXPECT_EQ(got.size(), expected.size()) << "a segment twice in tile " << tx << ", " << ty;
      for (std::size_t i = 1; i < got.size(); ++i)
        EXPECT_LT(got[i - 1], got[i]) << "tile " << tx << ", " << ty << " at " << i;
      placed += got.size();
    }
  for (std::size_t s = 0; s < ribbons.segment_count(); ++s) visible += ribbons.visible(s);
  EXPECT_GT(visible, 0u);
  EXPECT_LT(visible, ribbons.segment_count());  // the transparent strands are left out
  EXPECT_GT(placed, visible);                   // many segments reach more than one tile
}

TEST(TileBins, SameBinsOnAnyThreadCount) {
  const Strands strands = random_strands(20000, 640, 480, 5);
  const BulkVector<glm::vec3> radiance(strands.points.size(), glm::vec3(1.0f));
  const StrandRibbons ribbons(strands, radiance, 0.5f);
  std::vector<std::vector<std::uint32_t>> reference;
  tbb::task_arena(1).execute([&] { reference = bins_of(TileBins(ribbons, 640, 480)); });
  for (const int threads : {2, 3, 8}) {
    std::vector<std::vector<std::uint32_t>> bins;
    tbb::task_arena(threads).execute([&] { bins = bins_of(TileBins(ribbons, 640, 480)); });
    EXPECT_EQ(bins, reference) << threads << " threads";
  }
}

TEST(TileBins, NoStrandsNoSegments) {
  const Strands none;
  const BulkVector<glm::vec3> radiance;
  const StrandRibbons ribbons(none, radiance, 0.5f);
  const TileBins bins(ribbons, 33, 1);
  ASSERT_EQ(bins.tiles_x(), 2);
  ASSERT_EQ(bins.tiles_y(), 1);
  EXPECT_TRUE(bins.segments(0, 0).empty());
  EXPECT_TRUE(bins.segments(1, 0).empty());
}

}  // namespace
}  // namespace fur
