// grow_fur: where strands grow, how many, and their shape (thesis section 4.3).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <tbb/global_control.h>

#include "common/sample.hpp"
#include "fur/error.hpp"
#include "fur/grow.hpp"
#include "grow/strand_shape.hpp"

namespace fur {
namespace {

// A surface z = slope * x over a size x size image, the whole image the object.
DepthField plane(int size, float slope = 0.0f, float mask_value = 1.0f) {
  DepthField f{Image(size, size, 1), Image(size, size, 3), Image(size, size, 1, mask_value)};
  const float inv = 1.0f / std::sqrt(1.0f + slope * slope);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      f.depth.at(x, y) = slope * (x + 0.5f);
      f.normals.at(x, y, 0) = -slope * inv;
      f.normals.at(x, y, 2) = inv;
    }
  return f;
}

// Straight strands along the normal: no styling, no randomness.
GrowSettings straight() {
  GrowSettings s;
  s.g_strength = 0.0f;
  s.hair_randomness = 0.0f;
  return s;
}

std::vector<glm::vec3> path_of(const Strands& s, std::size_t i) {
  std::vector<glm::vec3> path;
  for (int j = 0; j <= s.segments; ++j) path.push_back(s.path_point(i, j));
  return path;
}

TEST(GrowFur, CountIsProportionalToHairDensity) {
  DepthField field = plane(200);
  GrowSettings s;
  s.hair_density = 100000;  // 2.5 strands a square pixel at a shorter edge of 200
  const double quads_area = 199.0 * 199.0;
  Strands a = grow_fur(field, {}, s);
  EXPECT_NEAR(a.strand_count(), 2.5 * quads_area, 0.05 * 2.5 * quads_area);
  s.hair_density = 20000;
  Strands b = grow_fur(field, {}, s);
  EXPECT_NEAR(b.strand_count(), 0.5 * quads_area, 0.05 * 0.5 * quads_area);
  EXPECT_EQ(estimate_growth(field, {}, s).strands, b.strand_count());
}

// hair_density counts strands per square of the image's unit: its shorter
// edge, but at least an eighth of the longer one. A 400x2 strip is 400 / 8 =
// 50 pixels a unit, so its 399 square pixels of quads hold 399 / 50^2 units:
// 79,800 strands at 5e5, where a 2-pixel unit made it 49.9 million. Up to an
// aspect of 8 the unit is the shorter edge, as before.
TEST(GrowFur, AThinImageGrowsNoMoreThanAFewTimesHairDensity) {
  GrowSettings s;
  s.hair_density = 500000;
  const DepthField strip{Image(400, 2, 1), Image(400, 2, 3, 0.0f), Image(400, 2, 1, 1.0f)};
  const double expected = 399.0 * 500000 / (50.0 * 50.0);
  // One strand more at most per triangle from the rounding (798 triangles).
  EXPECT_NEAR(static_cast<double>(estimate_growth(strip, {}, s).strands), expected, 800.0);

  const DepthField wide{Image(160, 20, 1), Image(160, 20, 3, 0.0f), Image(160, 20, 1, 1.0f)};
  const double in_shorter_edges = 159.0 * 19.0 * 500000 / (20.0 * 20.0);
  EXPECT_NEAR(static_cast<double>(estimate_growth(wide, {}, s).strands), in_shorter_edges, 0.01 * in_shorter_edges);
}

TEST(GrowFur, CountFollowsTheDensityMapAndBlackGetsNone) {
  DepthField field = plane(200);
  FurMaps maps;
  maps.density = Image(200, 200, 1);
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 200; ++x) maps.density.at(x, y) = x < 60 ? 0.0f : (x < 130 ? 0.5f : 1.0f);
  GrowSettings s;
  s.hair_density = 80000;  // 2 a square pixel
  Strands strands = grow_fur(field, maps, s);
  std::size_t black = 0, half = 0, full = 0;
  for (std::size_t i = 0; i < strands.strand_count(); ++i) {
    const float x = strands.root(i).x;
    if (x < 59.5f) ++black;
    else if (x > 61.5f && x < 128.5f) ++half;
    else if (x > 131.5f) ++full;
  }
  EXPECT_EQ(black, 0u);
  const double half_expected = 2.0 * 0.5 * 67.0 * 199.0, full_expected = 2.0 * (199.5 - 131.5) * 199.0;
  EXPECT_NEAR(half, half_expected, 0.05 * half_expected);
  EXPECT_NEAR(full, full_expected, 0.05 * full_expected);
}

TEST(GrowFur, NoRootOutsideTheMask) {
  DepthField field = plane(160);
  for (int y = 0; y < 160; ++y)
    for (int x = 0; x < 160; ++x)
      field.mask.at(x, y) = std::hypot(x - 80.0f, y - 80.0f) < 50.0f ? 1.0f : 0.0f;
  Strands strands = grow_fur(field, {}, GrowSettings{});
  ASSERT_GT(strands.strand_count(), 1000u);
  for (std::size_t i = 0; i < strands.strand_count(); ++i) {
    const glm::vec3 r = strands.root(i);
    ASSERT_GT(sample_bilinear(field.mask, r.x, r.y), 0.0f) << r.x << "," << r.y;
  }
}

double nearest_neighbour_spread(const std::vector<glm::vec2>& points) {
  // Coefficient of variation (std / mean) of each point's distance to its
  // nearest neighbour: 0 for a perfect lattice, about 0.52 for uniform random points.
  std::vector<double> d;
  for (std::size_t i = 0; i < points.size(); ++i) {
    double best = 1e30;
    for (std::size_t j = 0; j < points.size(); ++j)
      if (i != j) best = std::min(best, static_cast<double>(glm::distance(points[i], points[j])));
    d.push_back(best);
  }
  double mean = 0, var = 0;
  for (double x : d) mean += x;
  mean /= d.size();
  for (double x : d) var += (x - mean) * (x - mean);
  return std::sqrt(var / d.size()) / mean;
}

// Measure: the coefficient of variation of nearest-neighbour distances.
TEST(GrowFur, RootsAreMoreEvenlySpreadThanRandomPoints) {
  DepthField field = plane(120);
  GrowSettings s;
  s.hair_density = 4000;  // about 0.28 a square pixel: 4000 strands
  Strands strands = grow_fur(field, {}, s);
  std::vector<glm::vec2> roots, random_points;
  for (std::size_t i = 0; i < strands.strand_count(); ++i)
    roots.emplace_back(strands.root(i).x, strands.root(i).y);
  std::mt19937 generator(7);
  std::uniform_real_distribution<float> coordinate(0.5f, 119.5f);
  for (std::size_t i = 0; i < roots.size(); ++i)
    random_points.emplace_back(coordinate(generator), coordinate(generator));
  const double spread_roots = nearest_neighbour_spread(roots);
  const double spread_random = nearest_neighbour_spread(random_points);
  std::printf("nearest-neighbour distance CV: roots %.3f, uniform random %.3f (%zu points)\n",
              spread_roots, spread_random, roots.size());
  EXPECT_LT(spread_roots, 0.8 * spread_random);
}

TEST(GrowFur, WithoutStylingAndRandomnessAStrandLeavesAlongTheNormal) {
  DepthField field = plane(64, 0.4f);
  Strands strands = grow_fur(field, {}, straight());
  ASSERT_GT(strands.strand_count(), 100u);
  const glm::vec3 normal = glm::normalize(glm::vec3(-0.4f, 0.0f, 1.0f));
  for (std::size_t i = 0; i < strands.strand_count(); i += 37) {
    glm::vec3 d = glm::normalize(strands.path_point(i, 1) - strands.root(i));
    ASSERT_GT(glm::dot(d, normal), std::cos(1.0f * 3.14159265f / 180.0f)) << i;
  }
}

TEST(GrowFur, AStrongStylingVectorBendsTheStrandTowardIt) {
  DepthField field = plane(64);
  GrowSettings s = straight();
  s.g_strength = 5.0f;
  s.g_x = 1.0f, s.g_y = 0.0f, s.g_z = 0.0f;
  Strands strands = grow_fur(field, {}, s);
  for (std::size_t i = 0; i < strands.strand_count(); i += 41) {
    const glm::vec3 first = glm::normalize(strands.path_point(i, 1) - strands.root(i));
    const glm::vec3 last = glm::normalize(strands.tip(i) - strands.path_point(i, s.hair_segments - 1));
    ASSERT_GT(last.x, first.x + 0.3f);  // turns toward +x
    ASSERT_GT(strands.tip(i).x - strands.root(i).x, 0.0f);
  }
}

// Eqs. 4.17-4.19 are solved, not stepped: half the segments give the same
// strands, every other point of them (up to the arc length each is scaled
// to, measured along its own points). The preview's quick strands rely on it.
TEST(GrowFur, AStrandsShapeDoesNotDependOnItsSegments) {
  DepthField field = plane(64, 0.3f);
  GrowSettings s;  // default styling and randomness
  s.hair_length = 0.1f;  // 6.4 pixels
  s.g_strength = 4.0f;
  GrowSettings half = s;
  half.hair_segments = s.hair_segments / 2;
  const Strands fine = grow_fur(field, {}, s), coarse = grow_fur(field, {}, half);
  ASSERT_EQ(fine.strand_count(), coarse.strand_count());
  ASSERT_GT(fine.strand_count(), 100u);
  for (std::size_t i = 0; i < fine.strand_count(); ++i)
    for (int j = 0; j <= half.hair_segments; ++j)
      ASSERT_LT(glm::distance(coarse.path_point(i, j), fine.path_point(i, 2 * j)), 0.02f * 6.4f)
          << "strand " << i << ", point " << j;
}

TEST(GrowFur, ArcLengthIsHairLengthTimesTheLengthMap) {
  DepthField field = plane(100);
  FurMaps maps;
  maps.length = Image(100, 100, 1);
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 100; ++x) maps.length.at(x, y) = x < 50 ? 0.5f : 1.0f;
  GrowSettings s;  // default styling and randomness
  s.hair_length = 0.05f;  // 5 pixels
  Strands strands = grow_fur(field, maps, s);
  for (std::size_t i = 0; i < strands.strand_count(); ++i) {
    const glm::vec3 root = strands.root(i);
    const float scale = sample_bilinear(maps.length, root.x, root.y);
    ASSERT_NEAR(arc_length(path_of(strands, i)), 5.0f * scale, 0.02f * 5.0f * scale) << i;
  }
}

TEST(GrowFur, WidthTapersAndOpacityFallsTowardTheTip) {
  DepthField field = plane(40);
  GrowSettings s;
  s.hair_width = 0.05f;  // 2 pixels at the root
  s.tip_width = 0.25f;
  s.tip_opacity = 0.1f;
  s.fur_opacity = 0.6f;
  Strands strands = grow_fur(field, {}, s);
  ASSERT_GT(strands.strand_count(), 0u);
  const std::size_t root = strands.path_index(0, 0), tip = strands.path_index(0, s.hair_segments);
  EXPECT_FLOAT_EQ(strands.points[root].w, 1.0f);
  EXPECT_FLOAT_EQ(strands.points[tip].w, 0.25f);
  EXPECT_FLOAT_EQ(strands.opacity[root], 0.6f);
  EXPECT_NEAR(strands.opacity[tip], 0.06f, 1e-6f);
  for (int j = 1; j <= s.hair_segments; ++j)
    EXPECT_LT(strands.points[root + j].w, strands.points[root + j - 1].w);
}

// The B-spline through the points (phantoms included) starts at the root and ends at the tip.
TEST(GrowFur, PhantomPointsPinTheCurveToRootAndTip) {
  Strands strands = grow_fur(plane(40), {}, GrowSettings{});
  for (std::size_t i = 0; i < strands.strand_count(); i += 17) {
    const std::size_t f = strands.first_point(i);
    const glm::vec3 start = (glm::vec3(strands.points[f]) + 4.0f * glm::vec3(strands.points[f + 1]) +
                             glm::vec3(strands.points[f + 2])) / 6.0f;
    const std::size_t l = f + strands.points_per_strand() - 1;
    const glm::vec3 end = (glm::vec3(strands.points[l - 2]) + 4.0f * glm::vec3(strands.points[l - 1]) +
                           glm::vec3(strands.points[l])) / 6.0f;
    ASSERT_LT(glm::distance(start, strands.root(i)), 1e-4f);
    ASSERT_LT(glm::distance(end, strands.tip(i)), 1e-4f);
  }
}

TEST(GrowFur, StrandsStayAboveTheSurface) {
  DepthField field = plane(64, 0.5f);
  GrowSettings s;
  s.g_x = 0.0f, s.g_y = 0.0f, s.g_z = -1.0f;  // styled into the surface
  s.g_strength = 5.0f;
  Strands strands = grow_fur(field, {}, s);
  for (std::size_t i = 0; i < strands.strand_count(); ++i)
    for (int j = 1; j <= s.hair_segments; ++j) {
      const glm::vec3 p = strands.path_point(i, j);
      ASSERT_GE(p.z, sample_bilinear(field.depth, p.x, p.y)) << i << " " << j;
    }
}

TEST(GrowFur, SameSeedSameStrandsWithOneAndTwoThreads) {
  DepthField field = plane(150, 0.2f);
  GrowSettings s;
  s.clumping = 0.5f, s.curl = 0.1f, s.length_variation = 0.3f;
  auto run = [&](int threads, int seed) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    GrowSettings t = s;
    t.seed = seed;
    return grow_fur(field, {}, t);
  };
  Strands one = run(1, 1), two = run(2, 1), other = run(2, 2);
  ASSERT_EQ(one.points.size(), two.points.size());
  EXPECT_TRUE(std::equal(one.points.begin(), one.points.end(), two.points.begin()));
  EXPECT_TRUE(std::equal(one.opacity.begin(), one.opacity.end(), two.opacity.begin()));
  EXPECT_FALSE(other.points.size() == one.points.size() &&
               std::equal(one.points.begin(), one.points.end(), other.points.begin()));
}

TEST(GrowFur, ClumpingGathersTheTips) {
  DepthField field = plane(80);
  GrowSettings s = straight();
  s.clumping = 1.0f;
  s.clump_size = 0.1f;  // 8 pixels: about 100 clumps
  Strands strands = grow_fur(field, {}, s);
  std::set<std::pair<int, int>> tip_cells;
  for (std::size_t i = 0; i < strands.strand_count(); ++i)
    tip_cells.insert({static_cast<int>(strands.tip(i).x), static_cast<int>(strands.tip(i).y)});
  EXPECT_GT(strands.strand_count(), 5000u);
  EXPECT_LT(tip_cells.size(), 200u);  // tips gather at the ~100 clump centres
}

TEST(GrowFur, CurlWindsTheStrandAroundItsAxis) {
  DepthField field = plane(40);
  GrowSettings s = straight();
  auto largest_bend = [&](float curl) {
    s.curl = curl;
    Strands strands = grow_fur(field, {}, s);
    float bend = 0.0f;
    for (int j = 0; j <= s.hair_segments; ++j) {
      glm::vec3 p = strands.path_point(0, j), a = strands.root(0), b = strands.tip(0);
      bend = std::max(bend, glm::length(glm::cross(p - a, glm::normalize(b - a))));
    }
    return bend / arc_length(path_of(strands, 0));
  };
  EXPECT_LT(largest_bend(0.0f), 1e-3f);
  EXPECT_GT(largest_bend(0.2f), 0.1f);
}

TEST(GrowFur, DirectionMapCombsTheFur) {
  DepthField field = plane(60);
  FurMaps maps;
  maps.direction = Image(60, 60, 3, 0.5f);
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 60; ++x) maps.direction.at(x, y, 0) = 1.0f;  // comb right
  GrowSettings s = straight();
  Strands strands = grow_fur(field, maps, s);
  for (std::size_t i = 0; i < strands.strand_count(); i += 23)
    ASSERT_GT(strands.tip(i).x - strands.root(i).x, 0.2f * s.hair_length * 60);
}

TEST(GrowFur, AllBlackDensityMapGrowsNothing) {
  FurMaps maps;
  maps.density = Image(50, 50, 1, 0.0f);
  Strands strands = grow_fur(plane(50), maps, GrowSettings{});
  EXPECT_EQ(strands.strand_count(), 0u);
  EXPECT_TRUE(strands.points.empty());
}

TEST(GrowFur, MapsOfAnotherSizeAreErrors) {
  FurMaps density, length, direction;
  density.density = Image(49, 50, 1, 1.0f);
  length.length = Image(50, 51, 1, 1.0f);
  direction.direction = Image(50, 50, 1, 1.0f);  // one channel, needs three
  EXPECT_THROW(grow_fur(plane(50), density, GrowSettings{}), Error);
  EXPECT_THROW(grow_fur(plane(50), length, GrowSettings{}), Error);
  EXPECT_THROW(grow_fur(plane(50), direction, GrowSettings{}), Error);
}

// 1e7 strands a unit on a 200x200 plane are 9.9 million strands, 2.2 GB of
// points: more than a FUR_MEMORY_LIMIT of 16 MiB allows.
TEST(GrowFur, TooManyStrandsIsAnErrorBeforeAllocating) {
  DepthField field = plane(200);
  GrowSettings s;
  s.hair_density = 1e7f;
  setenv("FUR_MEMORY_LIMIT", "16M", 1);
  try {
    grow_fur(field, {}, s);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("would grow 99"), std::string::npos) << message;
    EXPECT_NE(message.find("need about 2.0 GiB"), std::string::npos) << message;
    EXPECT_NE(message.find("more than the 16 MiB available; lower hair_density"), std::string::npos) << message;
  }
  unsetenv("FUR_MEMORY_LIMIT");
}

}  // namespace
}  // namespace fur
