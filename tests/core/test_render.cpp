// render_fur: coverage, widening, shadows and determinism of the fur layer.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <tbb/global_control.h>

#include "fur/error.hpp"
#include "fur/grow.hpp"
#include "fur/quick_render.hpp"
#include "fur/render.hpp"
#include "hand_strands.hpp"
#include "render/fur_shadows.hpp"
#include "render/strand_shading.hpp"

namespace fur {
namespace {

std::vector<glm::vec3> line(glm::vec3 a, glm::vec3 b, int segments = 4) {
  std::vector<glm::vec3> path;
  for (int j = 0; j <= segments; ++j) path.push_back(glm::mix(a, b, static_cast<float>(j) / segments));
  return path;
}

DepthField flat_field(int size) {
  DepthField f{Image(size, size, 1), Image(size, size, 3), Image(size, size, 1, 1.0f)};
  for (std::size_t i = 0; i < f.normals.pixel_count(); ++i) f.normals.pixels[3 * i + 2] = 1.0f;
  return f;
}

LightSet light_from(glm::vec3 direction) {
  return {{DirectionalLight{glm::normalize(direction), glm::vec3(1.0f)}}};
}

float column_alpha(const FurLayer& layer, int x) {
  float sum = 0.0f;
  for (int y = 0; y < layer.rgba.height; ++y) sum += layer.rgba.at(x, y, 3);
  return sum;
}

TEST(RenderFur, StrandOfKnownWidthAndOpacityGivesItsCoverage) {
  DepthField field = flat_field(64);
  // 3 pixels wide, opacity 0.5, lying 5 pixels above the surface along y = 32.
  Strands strands = strands_from({line({8, 32, 5}, {56, 32, 5})}, 1.5f, 0.5f);
  LightSet lights = light_from({0, 0, 1});
  FurLayer layer = render_fur({field, strands, lights}, Settings{});
  // Each column holds 1.5 pixels of alpha (3 wide at 0.5); on average over the
  // strand within 2%, and no column far off.
  float total = 0.0f;
  for (int x = 16; x < 48; ++x) {
    total += column_alpha(layer, x);
    EXPECT_NEAR(column_alpha(layer, x), 1.5f, 0.1f * 1.5f) << x;
  }
  EXPECT_NEAR(total / 32, 1.5f, 0.02f * 1.5f);
  EXPECT_NEAR(layer.rgba.at(30, 31, 3), 0.5f, 0.01f);  // fully inside the strand
  for (int y = 0; y < 28; ++y) ASSERT_EQ(layer.rgba.at(30, y, 3), 0.0f);
  EXPECT_EQ(layer.rgba.at(2, 32, 3), 0.0f);            // beyond its root
  EXPECT_NEAR(layer.depth.at(30, 32), 5.0f, 0.1f);
}

TEST(RenderFur, DenseFurIsOpaque) {
  DepthField field = flat_field(32);
  std::vector<std::vector<glm::vec3>> paths;
  for (int k = 0; k < 12; ++k) paths.push_back(line({2, 16, 2.0f + k}, {30, 16, 2.0f + k}));
  Strands strands = strands_from(paths, 2.0f, 0.6f);
  LightSet lights = light_from({0, 0, 1});
  FurLayer layer = render_fur({field, strands, lights}, Settings{});
  EXPECT_GT(layer.rgba.at(16, 16, 3), 0.99f);
}

// A strand a fifth of a pixel wide is drawn one pixel wide at a fifth of its
// opacity: the right average coverage, the same in every column (no steps).
TEST(RenderFur, SubPixelStrandHasItsAverageCoverageWithoutSteps) {
  DepthField field = flat_field(64);
  Strands strands = strands_from({line({4, 20.3f, 5}, {60, 27.7f, 5}, 8)}, 0.1f, 1.0f);
  LightSet lights = light_from({0, 0, 1});
  Settings settings;
  settings.render.samples = 64;  // enough that sampling noise stays well under the steps looked for
  FurLayer layer = render_fur({field, strands, lights}, settings);
  // Per column, a line of slope s covers width * sqrt(1 + s^2) pixels vertically.
  const float slope = 7.4f / 56.0f, expected = 0.2f * std::sqrt(1.0f + slope * slope);
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int x = 10; x < 55; ++x, ++n) {
    const float a = column_alpha(layer, x);
    sum += a, sum2 += a * a;
    EXPECT_NEAR(a, expected, 0.1f * expected) << x;
  }
  const double mean = sum / n, deviation = std::sqrt(sum2 / n - mean * mean);
  EXPECT_LT(deviation / mean, 0.05);
}

TEST(RenderFur, FurLitFromOneSideIsDarkerOnTheFarSide) {
  const int size = 96;
  DepthField field{Image(size, size, 1), Image(size, size, 3), Image(size, size, 1)};
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const float u = (x + 0.5f - 48) / 36, v = (y + 0.5f - 48) / 36, r2 = u * u + v * v;
      if (r2 >= 1.0f) continue;
      const float z = std::sqrt(1 - r2);
      field.depth.at(x, y) = 36 * z;
      field.mask.at(x, y) = 1.0f;
      field.normals.at(x, y, 0) = u, field.normals.at(x, y, 1) = v, field.normals.at(x, y, 2) = z;
    }
  for (std::size_t i = 0; i < field.normals.pixel_count(); ++i)
    if (field.mask.pixels[i] == 0.0f) field.normals.pixels[3 * i + 2] = 1.0f;
  GrowSettings grow;
  grow.hair_density = 60000;
  grow.fur_opacity = 0.6f;
  Strands strands = grow_fur(field, {}, grow);
  LightSet lights = light_from({1, 0, 0.3f});
  FurLayer layer = render_fur({field, strands, lights}, Settings{});
  double lit = 0, dark = 0;
  for (int y = 30; y < 66; ++y) {
    for (int x = 60; x < 80; ++x) lit += layer.rgba.at(x, y, 1) * layer.rgba.at(x, y, 3);
    for (int x = 16; x < 36; ++x) dark += layer.rgba.at(x, y, 1) * layer.rgba.at(x, y, 3);
  }
  EXPECT_GT(lit, 3.0 * dark);
}

// Lights of 0.6 and four of 0.05 from one direction at 4 light samples a
// point: the first takes the three strata of its 3/4 energy share, each
// weighing 1 / (0.75 * 4); the fourth falls on one of the others, weighing
// 1 / (0.0625 * 4). The shading keeps a light chosen three times once, with
// the three weights summed: the points get what one light of 0.8 gives them.
TEST(StrandShading, ALightChosenByManyStrataCountsWithAllTheirWeights) {
  const DepthField field = flat_field(32);
  const Strands strands = strands_from({line({6, 16, 5}, {26, 16, 9}, 8)}, 1.0f, 0.8f);
  const glm::vec3 from(0.3f, -0.2f, 1.0f);
  LightSet five{{DirectionalLight{glm::normalize(from), glm::vec3(0.6f)}}};
  for (int l = 0; l < 4; ++l) five.lights.push_back(DirectionalLight{glm::normalize(from), glm::vec3(0.05f)});
  const LightSet one{{DirectionalLight{glm::normalize(from), glm::vec3(0.8f)}}};
  Settings settings;
  settings.render.light_samples = 4;
  const auto shade = [&](const LightSet& lights) {
    const FurShadows shadows(strands, field, lights.lights, settings.light.shadowmap_resolution,
                             settings.light.deep_shadows);
    return shade_strand_points({field, strands, lights}, settings, shadows, {});
  };
  const BulkVector<glm::vec3> by_five = shade(five), by_one = shade(one);
  for (int j = 0; j <= strands.segments; ++j) {
    const std::size_t i = strands.path_index(0, j);
    ASSERT_GT(by_one[i].g, 0.01f) << "point " << j;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(by_five[i][c], by_one[i][c], 1e-4f * by_one[i][c]) << "point " << j;
  }
}

// Every other point of a strand is shaded, and the tip; each point between
// takes the mean of its neighbours. A strand of under 4 segments is shaded
// at every point: on a bent one, no point's light is its neighbours' mean.
TEST(StrandShading, PointsBetweenShadedOnesTakeTheirNeighboursMean) {
  const DepthField field = flat_field(48);
  // Quarter arcs, from rising to lying flat: the tangent, and so the light, turns along them.
  const auto arc = [](int segments) {
    std::vector<glm::vec3> path;
    for (int j = 0; j <= segments; ++j) {
      const float angle = 1.5708f * j / segments;
      path.emplace_back(8 + 24 * (1 - std::cos(angle)), 24, 2 + 24 * std::sin(angle));
    }
    return path;
  };
  const Strands long_one = strands_from({arc(9)}, 1.0f, 0.8f);
  const Strands short_one = strands_from({arc(3)}, 1.0f, 0.8f);
  const LightSet lights = light_from({0.3f, 0.8f, 0.6f});
  Settings settings;
  const auto shade = [&](const Strands& strands) {
    const FurShadows shadows(strands, field, lights.lights, settings.light.shadowmap_resolution,
                             settings.light.deep_shadows);
    return shade_strand_points({field, strands, lights}, settings, shadows, {});
  };
  const BulkVector<glm::vec3> radiance = shade(long_one);
  ASSERT_EQ(long_one.segments, 9);
  for (int j = 0; j <= 9; ++j) {
    const std::size_t i = long_one.path_index(0, j);
    ASSERT_GT(radiance[i].g, 0.01f) << "point " << j;
    if (j % 2 == 1 && j < 9) EXPECT_EQ(radiance[i], 0.5f * (radiance[i - 1] + radiance[i + 1])) << "point " << j;
  }
  const BulkVector<glm::vec3> short_radiance = shade(short_one);
  ASSERT_EQ(short_one.segments, 3);
  for (int j = 1; j < 3; ++j) {
    const std::size_t i = short_one.path_index(0, j);
    EXPECT_GT(glm::length(short_radiance[i] - 0.5f * (short_radiance[i - 1] + short_radiance[i + 1])), 1e-4f)
        << "point " << j;
  }
}

TEST(RenderFur, SameLayerWithOneAndTwoThreads) {
  DepthField field = flat_field(48);
  GrowSettings grow;
  grow.hair_density = 20000;
  Strands strands = grow_fur(field, {}, grow);
  LightSet lights = light_from({-1, -1, 1});
  Settings settings;
  settings.render.samples = 4;
  auto run = [&](int threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    return render_fur({field, strands, lights}, settings).rgba.pixels;
  };
  EXPECT_EQ(run(1), run(2));
}

TEST(RenderFur, NoStrandsGiveAnEmptyLayer) {
  DepthField field = flat_field(16);
  Strands none;
  none.segments = 8;
  LightSet lights = light_from({0, 0, 1});
  FurLayer layer = render_fur({field, none, lights}, Settings{});
  for (float a : layer.coverage.pixels) ASSERT_EQ(a, 0.0f);
  Image background(16, 16, 3, 0.25f);
  Image result = composite_over(layer, background);
  EXPECT_EQ(result.pixels, background.pixels);
}

TEST(RenderFur, CompositeIsFurOverBackground) {
  FurLayer layer{Image(1, 1, 4), Image(1, 1, 1), Image(1, 1, 1)};
  layer.rgba.pixels = {1.0f, 0.5f, 0.0f, 0.25f};
  Image background(1, 1, 3, 0.4f);
  Image result = composite_over(layer, background);
  EXPECT_FLOAT_EQ(result.pixels[0], 0.25f * 1.0f + 0.75f * 0.4f);
  EXPECT_FLOAT_EQ(result.pixels[1], 0.25f * 0.5f + 0.75f * 0.4f);
  EXPECT_FLOAT_EQ(result.pixels[2], 0.75f * 0.4f);
}

// A photo with a transparent background stays transparent where no fur is,
// and fur over it is as opaque as the fur: straight alpha on both sides.
TEST(RenderFur, CompositeOverTransparencyKeepsAlpha) {
  FurLayer layer{Image(2, 1, 4), Image(2, 1, 1), Image(2, 1, 1)};
  layer.rgba.pixels = {1.0f, 0.5f, 0.0f, 0.25f, 0.0f, 0.0f, 0.0f, 0.0f};
  Image background(2, 1, 4, 0.0f);
  background.pixels = {0.4f, 0.4f, 0.4f, 0.5f, 0.2f, 0.6f, 0.8f, 0.0f};
  Image result = composite_over(layer, background);
  ASSERT_EQ(result.channels, 4);
  const float alpha = 0.25f + 0.75f * 0.5f;
  EXPECT_FLOAT_EQ(result.at(0, 0, 3), alpha);
  EXPECT_FLOAT_EQ(result.at(0, 0, 0), (0.25f * 1.0f + 0.75f * 0.5f * 0.4f) / alpha);
  EXPECT_FLOAT_EQ(result.at(0, 0, 2), (0.75f * 0.5f * 0.4f) / alpha);
  EXPECT_EQ(result.at(1, 0, 3), 0.0f);  // nothing over nothing
  EXPECT_THROW(composite_over(layer, Image(2, 1, 1)), Error);
  EXPECT_THROW(composite_over(layer, Image(3, 1, 3)), Error);
}

// Auto intensity: the fur's own colour's luminance over the rendered fur's,
// weighted by mask x alpha; its own colour is the colour map under it, or
// the model's colour.
TEST(RenderFur, MatchingIntensityMakesTheFurAsBrightAsItsColour) {
  FurLayer fur{Image(3, 1, 4), Image(3, 1, 1), Image(3, 1, 1)};
  fur.rgba.pixels = {0.1f, 0.1f, 0.1f, 1.0f, /**/ 0.2f, 0.2f, 0.2f, 0.5f, /**/ 9.0f, 9.0f, 9.0f, 1.0f};
  DepthField field{Image(3, 1, 1), Image(3, 1, 3), Image(3, 1, 1, 1.0f)};
  field.mask.pixels[2] = 0.0f;  // the third pixel is not the object
  Image photo(3, 1, 3, 0.0f);
  photo.pixels = {0.3f, 0.3f, 0.3f, 0.5f, 0.5f, 0.5f, 0.0f, 0.0f, 0.0f};
  const Strands none;
  const LightSet lights;
  Settings settings;
  // Coloured by the photo: (1 * 0.3 + 0.5 * 0.5) / (1 * 0.1 + 0.5 * 0.2) = 0.55 / 0.2.
  EXPECT_NEAR(matching_intensity(fur, {field, none, lights, &photo}, settings), 2.75f, 1e-5f);
  // Its own grey 0.4: (1.5 * 0.4) / 0.2.
  settings.shade.fur_diffuse_r = settings.shade.fur_diffuse_g = settings.shade.fur_diffuse_b = 0.4f;
  EXPECT_NEAR(matching_intensity(fur, {field, none, lights}, settings), 3.0f, 1e-5f);
  scale_fur_color(fur, 2.0f);
  EXPECT_FLOAT_EQ(fur.rgba.pixels[4], 0.4f);
  EXPECT_FLOAT_EQ(fur.rgba.pixels[7], 0.5f);  // alpha stays
  // No fur: nothing to match, 1.
  EXPECT_EQ(matching_intensity(FurLayer{Image(3, 1, 4), Image(3, 1, 1), Image(3, 1, 1)}, {field, none, lights}, settings),
            1.0f);
  EXPECT_THROW(matching_intensity(fur, {field, none, lights, &fur.depth}, settings), Error);
}

// The preview's quick settings thin the strands but keep the fur's coverage.
TEST(RenderFur, QuickSettingsKeepTheCoverage) {
  const int size = 96;
  DepthField field = flat_field(size);
  Settings full;
  full.grow.hair_density = 8e4f;
  const Settings quick = quick_render_settings(full, 0.1f);
  EXPECT_EQ(quick.render.samples, 1);
  EXPECT_LE(quick.light.light_count, kQuickLights);
  const auto mean_alpha = [&](const Settings& s) {
    const Strands strands = grow_fur(field, {}, s.grow);
    const LightSet lights = light_from({0, 0, 1});
    const FurLayer layer = render_fur({field, strands, lights}, s);
    double sum = 0;
    for (int y = 16; y < size - 16; ++y)
      for (int x = 16; x < size - 16; ++x) sum += layer.rgba.at(x, y, 3);
    return sum / ((size - 32) * (size - 32));
  };
  const double a_full = mean_alpha(full), a_quick = mean_alpha(quick);
  EXPECT_GT(a_full, 0.15);
  EXPECT_NEAR(a_quick, a_full, 0.15 * a_full);
  EXPECT_THROW(quick_render_settings(full, 0.0f), Error);
}

// Quick strands have half the segments, within bounds a curl needs.
TEST(RenderFur, QuickStrandsHaveHalfTheSegments) {
  GrowSettings full;
  full.hair_segments = 8;
  EXPECT_EQ(quick_render_settings({.grow = full}, 0.1f).grow.hair_segments, 4);
  full.hair_segments = 20;
  EXPECT_EQ(quick_segments(full), 10);
  full.hair_segments = 6;
  EXPECT_EQ(quick_segments(full), kQuickMinSegments);
  full.hair_segments = 3;  // never more than the full strands have
  EXPECT_EQ(quick_segments(full), 3);
  // Four segments a turn of curl: 2.5 turns keep 10 of 12.
  full.hair_segments = 12, full.curl = 0.2f, full.curl_turns = 2.5f;
  EXPECT_EQ(quick_segments(full), 10);
  full.curl = 0.0f;  // no curl, no such need
  EXPECT_EQ(quick_segments(full), 6);
}

}  // namespace
}  // namespace fur
