// FurShadows: light through fur layers, the object's own shadow, determinism
// and the cost of the 65-light budget case.

#include "render/fur_shadows.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <glm/vec2.hpp>

#include "fur/error.hpp"
#include "hand_strands.hpp"

namespace fur {
namespace {

// ---- Scenes by hand ----------------------------------------------------------

// Collects strand paths (all with the same number of segments) into Strands.
class StrandBuilder {
 public:
  StrandBuilder(float radius, float opacity) : radius_(radius), opacity_(opacity) {}

  StrandBuilder& add(const std::vector<glm::vec3>& path) {
    add_strand(strands_, path, radius_, opacity_);
    return *this;
  }
  Strands build() const { return strands_; }

 private:
  float radius_, opacity_;
  Strands strands_;
};

std::vector<glm::vec3> straight(const glm::vec3& from, const glm::vec3& to, int segments) {
  std::vector<glm::vec3> path;
  for (int j = 0; j <= segments; ++j) path.push_back(from + (to - from) * (float(j) / segments));
  return path;
}

// A depth field of `size` x `size` pixels from height(x, y) at pixel centres;
// the mask is where the height is defined (finite).
template <typename Height>
DepthField field_from(int size, Height&& height) {
  DepthField field{Image(size, size, 1), Image(size, size, 3), Image(size, size, 1)};
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const float h = height(x + 0.5f, y + 0.5f);
      if (!std::isfinite(h)) continue;
      field.depth.at(x, y) = h;
      field.mask.at(x, y) = 1.0f;
      field.normals.at(x, y, 2) = 1.0f;  // FurShadows reads only depth and mask
    }
  return field;
}

DepthField flat_field(int size) {
  return field_from(size, [](float, float) { return 0.0f; });
}

// A hemisphere of `radius` centred on the image.
DepthField hemisphere_field(int size, float radius) {
  const float c = 0.5f * size;
  return field_from(size, [=](float x, float y) {
    const float r2 = (x - c) * (x - c) + (y - c) * (y - c);
    return r2 < radius * radius ? std::sqrt(radius * radius - r2) : NAN;
  });
}

DirectionalLight light_from(const glm::vec3& direction) {
  return {glm::normalize(direction), glm::vec3(1.0f)};
}

const std::vector<DirectionalLight> kFromCamera = {light_from({0, 0, 1})};

// `count` short horizontal strands (4 px, 2 segments, width 1 px) scattered
// over the 40 x 40 square at (12..52, 12..52), at height z.
Strands fur_layer(int count, float z, float opacity) {
  std::mt19937 random(7);
  std::uniform_real_distribution<float> position(12.0f, 52.0f), angle(0.0f, 6.2831853f);
  StrandBuilder builder(0.5f, opacity);
  for (int i = 0; i < count; ++i) {
    const glm::vec3 centre(position(random), position(random), z);
    const float a = angle(random);
    const glm::vec3 half(2.0f * std::cos(a), 2.0f * std::sin(a), 0.0f);
    builder.add(straight(centre - half, centre + half, 2));
  }
  return builder.build();
}

// The mean transmittance over a grid of points at height z under the layer's middle.
float mean_under_layer(const FurShadows& shadows, float z) {
  float sum = 0.0f;
  int n = 0;
  for (float y = 22.0f; y <= 42.0f; y += 2.0f)
    for (float x = 22.0f; x <= 42.0f; x += 2.0f, ++n) sum += shadows.transmittance(0, {x, y, z});
  return sum / n;
}

// ---- Behaviour ---------------------------------------------------------------

TEST(FurShadows, BareFlatSurfaceLitFromTheCameraIsLit) {
  const FurShadows shadows(Strands{}, flat_field(64), kFromCamera, 512, true);
  ASSERT_EQ(shadows.light_count(), 1u);
  EXPECT_FLOAT_EQ(shadows.transmittance(0, {32.0f, 32.0f, 2.0f}), 1.0f);
  EXPECT_FLOAT_EQ(shadows.transmittance(0, {10.5f, 50.5f, 0.0f}), 1.0f);  // on the surface itself
}

TEST(FurShadows, PointsBehindTheSurfaceAreDark) {
  const FurShadows shadows(Strands{}, flat_field(64), kFromCamera, 512, true);
  EXPECT_FLOAT_EQ(shadows.transmittance(0, {32.0f, 32.0f, -5.0f}), 0.0f);
  // A light from below the image plane reaches nothing in front of the object.
  const FurShadows from_behind(Strands{}, flat_field(64), {light_from({0, 0, -1})}, 512, true);
  EXPECT_FLOAT_EQ(from_behind.transmittance(0, {32.0f, 32.0f, 3.0f}), 0.0f);
}

TEST(FurShadows, RefusesDepthAndMaskOfDifferentSizes) {
  DepthField field = flat_field(64);
  field.mask = Image(32, 32, 1, 1.0f);
  EXPECT_THROW(FurShadows(Strands{}, field, kFromCamera, 512, true), Error);
}

TEST(FurShadows, PointsOutsideTheMapAreLit) {
  const FurShadows shadows(fur_layer(500, 10.0f, 0.5f), flat_field(64), kFromCamera, 256, true);
  EXPECT_FLOAT_EQ(shadows.transmittance(0, {-500.0f, 32.0f, 2.0f}), 1.0f);
  EXPECT_FLOAT_EQ(shadows.transmittance(0, {32.0f, 900.0f, 2.0f}), 1.0f);
}

TEST(FurShadows, NoLightsNoMaps) {
  const FurShadows shadows(fur_layer(10, 10.0f, 0.5f), flat_field(16), {}, 512, true);
  EXPECT_EQ(shadows.light_count(), 0u);
}

TEST(FurShadows, MemoryBoundCountsTheCappedMapsAndTheirScratch) {
  // One light at 512: (512 + 2)^2 texels with the margin, a 64-byte cell and
  // 100 bytes of build scratch each.
  EXPECT_EQ(FurShadows::memory_bound(512, 1, 4), 514u * 514u * (64u + 100u));
  // 65 lights share 256 MiB: 254 texels a side (sqrt(2^22 / 65)); two
  // threads build two maps at once.
  EXPECT_EQ(FurShadows::memory_bound(512, 65, 2), 256u * 256u * (65u * 64u + 2u * 100u));
  EXPECT_EQ(FurShadows::memory_bound(512, 0, 2), 0u);
  // The maps built hold no more than the bound counts for them.
  const FurShadows shadows(fur_layer(500, 10.0f, 0.5f), flat_field(64), kFromCamera, 512, true);
  EXPECT_GT(shadows.bytes(), 0u);
  EXPECT_LE(shadows.bytes(), 514u * 514u * 64u);
}

TEST(FurShadows, ThinFurLayerCastsPartialShadowAndDenserLessLight) {
  const DepthField field = flat_field(64);
  const FurShadows sparse(fur_layer(2000, 10.0f, 0.3f), field, kFromCamera, 512, true);
  const FurShadows dense(fur_layer(4000, 10.0f, 0.3f), field, kFromCamera, 512, true);
  const float sparse_light = mean_under_layer(sparse, 2.0f);
  const float dense_light = mean_under_layer(dense, 2.0f);
  std::printf("  under the layer: 2000 strands %.3f, 4000 strands %.3f\n", sparse_light, dense_light);
  EXPECT_GT(sparse_light, 0.05f);
  EXPECT_LT(sparse_light, 0.95f);
  EXPECT_LT(dense_light, sparse_light - 0.02f);
  // Every single point under it is partly shadowed too, not only the mean.
  const float middle = sparse.transmittance(0, {32.0f, 32.0f, 2.0f});
  EXPECT_GT(middle, 0.0f);
  EXPECT_LT(middle, 0.95f);
  // Above the layer nothing is in the way.
  EXPECT_FLOAT_EQ(mean_under_layer(sparse, 14.0f), 1.0f);
}

TEST(FurShadows, OpaqueFurLayerBlocksTheLight) {
  const FurShadows opaque(fur_layer(2000, 10.0f, 0.3f), flat_field(64), kFromCamera, 512, false);
  EXPECT_LT(mean_under_layer(opaque, 2.0f), 0.02f);
  EXPECT_LT(opaque.transmittance(0, {32.0f, 32.0f, 2.0f}), 0.05f);
}

TEST(FurShadows, LayerStrandsDoNotShadowThemselves) {
  // The layer's own points sit at its depth: the fur there is their own.
  const Strands layer = fur_layer(2000, 10.0f, 0.3f);
  const FurShadows shadows(layer, flat_field(64), kFromCamera, 512, true);
  float darkest = 1.0f;
  for (std::size_t s = 0; s < layer.strand_count(); ++s)
    for (int j = 0; j <= layer.segments; ++j)
      darkest = std::min(darkest, shadows.transmittance(0, layer.path_point(s, j)));
  EXPECT_GT(darkest, 0.95f);
}

TEST(FurShadows, LoneStrandIsNotShadowedByItselfAcrossTheLight) {
  // A strand tilted 45 degrees from one light and square across the other.
  const DepthField field = flat_field(64);
  const std::vector<DirectionalLight> lights = {light_from({0, 0, 1}), light_from({-1, 0, 1})};
  const Strands tilted = StrandBuilder(0.6f, 0.8f).add(straight({20, 32, 0}, {44, 32, 24}, 8)).build();
  const FurShadows shadows(tilted, field, lights, 1024, true);
  for (int j = 0; j <= tilted.segments; ++j) {
    EXPECT_GT(shadows.transmittance(0, tilted.path_point(0, j)), 0.9f) << "from the camera, point " << j;
    EXPECT_GT(shadows.transmittance(1, tilted.path_point(0, j)), 0.9f) << "across, point " << j;
  }
}

TEST(FurShadows, HemisphereShadowsItsFarSide) {
  // Lit from +x: the +x flank faces the light, the -x flank lies behind the body.
  const DepthField field = hemisphere_field(128, 40.0f);
  const std::vector<DirectionalLight> from_right = {light_from({1, 0, 0})};
  const glm::vec3 centre(64.0f, 64.0f, 0.0f);
  const float tilt = glm::radians(50.0f), above = 41.5f;  // 1.5 px off the surface
  const glm::vec3 lit_flank = centre + above * glm::vec3(std::sin(tilt), 0, std::cos(tilt));
  const glm::vec3 far_flank = centre + above * glm::vec3(-std::sin(tilt), 0, std::cos(tilt));
  for (int resolution : {256, 1024}) {
    const FurShadows shadows(Strands{}, field, from_right, resolution, true);
    EXPECT_GT(shadows.transmittance(0, lit_flank), 0.9f) << resolution;
    EXPECT_LT(shadows.transmittance(0, far_flank), 0.1f) << resolution;
    // Beyond the body's top the light passes over it.
    EXPECT_GT(shadows.transmittance(0, centre + glm::vec3(-30, 0, 45)), 0.9f) << resolution;
  }
}

// ---- A furry hemisphere: many strands, the budget case -------------------------

// Strands on a hemisphere of `radius` centred on a `size` image: roots on a
// jittered grid in rows (the order grow_fur makes), `segments` segments of
// `step` px leaning out and combed down, thinning and fading to the tip.
Strands furry_hemisphere(int size, float radius, std::size_t wanted, int segments, float step) {
  const float c = 0.5f * size, spacing = std::sqrt(3.14159265f * radius * radius / wanted);
  std::vector<glm::vec2> roots;
  std::mt19937 random(11);
  std::uniform_real_distribution<float> jitter(0.0f, spacing);
  for (float y = c - radius; y < c + radius && roots.size() < wanted; y += spacing)
    for (float x = c - radius; x < c + radius && roots.size() < wanted; x += spacing) {
      const glm::vec2 root(x + jitter(random), y + jitter(random));
      if (glm::distance(root, glm::vec2(c)) < radius - 1.0f) roots.push_back(root);
    }

  Strands strands;
  strands.segments = segments;
  strands.points.resize(roots.size() * strands.points_per_strand());
  strands.opacity.resize(strands.points.size());
  tbb::parallel_for(std::size_t(0), roots.size(), [&](std::size_t s) {
    const glm::vec2 r = roots[s] - glm::vec2(c);
    const glm::vec3 root(roots[s], std::sqrt(radius * radius - glm::dot(r, r)));
    const glm::vec3 normal = glm::normalize(root - glm::vec3(c, c, 0.0f));
    glm::vec3 p = root, direction = glm::normalize(normal + glm::vec3(0, 0.6f, 0));
    for (int j = 0; j <= segments; ++j) {
      const float t = float(j) / segments;
      const std::size_t i = strands.path_index(s, j);
      strands.points[i] = glm::vec4(p, 0.75f * (1.0f - 0.8f * t));
      strands.opacity[i] = 0.5f * (1.0f - 0.9f * t);
      p += step * direction;
      direction = glm::normalize(direction + glm::vec3(0, 0.25f, 0));
    }
    const std::size_t first = strands.first_point(s), last = strands.path_index(s, segments);
    strands.points[first] = 2.0f * strands.points[first + 1] - strands.points[first + 2];
    strands.points[last + 1] = 2.0f * strands.points[last] - strands.points[last - 1];
    strands.opacity[first] = strands.opacity[first + 1];
    strands.opacity[last + 1] = strands.opacity[last];
  });
  return strands;
}

// `count` lights spread over the half of the sphere toward the camera.
std::vector<DirectionalLight> lights_toward_camera(int count) {
  std::vector<DirectionalLight> lights;
  for (int i = 0; i < count; ++i) {
    const float z = 1.0f - (i + 0.5f) / count * 0.95f, r = std::sqrt(1.0f - z * z);
    const float a = 2.39996323f * i;  // the golden angle: no two lights line up
    lights.push_back(light_from({r * std::cos(a), r * std::sin(a), z}));
  }
  return lights;
}

TEST(FurShadows, FurOnHemisphereDarkensTowardTheRoots) {
  const Strands fur = furry_hemisphere(256, 90.0f, 20000, 8, 2.0f);
  const FurShadows shadows(fur, hemisphere_field(256, 90.0f), kFromCamera, 512, true);
  double roots = 0.0, tips = 0.0;
  for (std::size_t s = 0; s < fur.strand_count(); ++s) {
    roots += shadows.transmittance(0, fur.root(s));
    tips += shadows.transmittance(0, fur.tip(s));
  }
  roots /= fur.strand_count(), tips /= fur.strand_count();
  std::printf("  furry hemisphere from the camera: roots %.3f, tips %.3f\n", roots, tips);
  EXPECT_LT(roots, tips - 0.1);
  EXPECT_GT(tips, 0.7);
}

// Strand points and random points in and around a furry hemisphere's scene.
std::vector<glm::vec3> probes_of(const Strands& fur, float extent) {
  std::vector<glm::vec3> probes;
  for (std::size_t i = 0; i < fur.points.size(); i += 3) probes.emplace_back(fur.points[i]);
  std::mt19937 random(3);
  std::uniform_real_distribution<float> anywhere(-20.0f, extent + 20.0f);
  for (int i = 0; i < 5000; ++i) probes.emplace_back(anywhere(random), anywhere(random), anywhere(random) * 0.5f);
  return probes;
}

TEST(FurShadows, InUnitRangeAndIndependentOfThreadCount) {
  const Strands fur = furry_hemisphere(192, 70.0f, 15000, 6, 2.5f);
  const DepthField field = hemisphere_field(192, 70.0f);
  const std::vector<DirectionalLight> lights = lights_toward_camera(7);
  const std::vector<glm::vec3> probes = probes_of(fur, 192.0f);
  const auto evaluate = [&](int threads, bool deep, int resolution) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    const FurShadows shadows(fur, field, lights, resolution, deep);
    std::vector<float> values;
    for (std::size_t l = 0; l < lights.size(); ++l)
      for (const glm::vec3& p : probes) values.push_back(shadows.transmittance(l, p));
    return values;
  };
  // 512: a texel under a pixel, every strand splatted; 64: 3 px texels, neighbouring strands merged.
  for (int resolution : {512, 64})
    for (bool deep : {true, false}) {
      const std::vector<float> one = evaluate(1, deep, resolution), two = evaluate(2, deep, resolution);
      ASSERT_EQ(one.size(), two.size());
      std::size_t unequal = 0, outside = 0;
      for (std::size_t i = 0; i < one.size(); ++i) {
        unequal += one[i] != two[i];
        outside += !(std::isfinite(one[i]) && one[i] >= 0.0f && one[i] <= 1.0f);
      }
      EXPECT_EQ(unequal, 0u) << resolution << (deep ? " deep" : " opaque");
      EXPECT_EQ(outside, 0u) << resolution << (deep ? " deep" : " opaque");
    }
}

TEST(FurShadows, SseLookupMatchesThePortableOne) {
  const Strands fur = furry_hemisphere(192, 70.0f, 15000, 6, 2.5f);
  const FurShadows shadows(fur, hemisphere_field(192, 70.0f), lights_toward_camera(5), 256, true);
  float worst = 0.0f;
  for (std::size_t l = 0; l < shadows.light_count(); ++l)
    for (const glm::vec3& p : probes_of(fur, 192.0f))
      worst = std::max(worst, std::abs(shadows.transmittance(l, p) - shadows.transmittance_portable(l, p)));
  EXPECT_LT(worst, 1e-5f);  // the two sum the four corners in different orders
}

// Coarse maps splat merged neighbouring strands; on average they must shade
// the fur as the fine maps, which splat every strand, do.
TEST(FurShadows, CoarseMapsAgreeWithFineOnesOnAverage) {
  const Strands fur = furry_hemisphere(256, 90.0f, 20000, 8, 2.0f);
  const DepthField field = hemisphere_field(256, 90.0f);
  const std::vector<DirectionalLight> lights = lights_toward_camera(4);
  const FurShadows fine(fur, field, lights, 512, true), coarse(fur, field, lights, 64, true);
  double fine_sum = 0.0, coarse_sum = 0.0;
  for (std::size_t l = 0; l < lights.size(); ++l)
    for (std::size_t s = 0; s < fur.strand_count(); ++s)
      for (int j = 0; j <= fur.segments; j += 4) {
        fine_sum += fine.transmittance(l, fur.path_point(s, j));
        coarse_sum += coarse.transmittance(l, fur.path_point(s, j));
      }
  const double samples = double(lights.size()) * fur.strand_count() * 3;
  std::printf("  mean over roots, middles and tips: fine maps %.3f, coarse maps %.3f\n", fine_sum / samples,
              coarse_sum / samples);
  EXPECT_NEAR(fine_sum / samples, coarse_sum / samples, 0.08);
}

// ---- Level of detail by light energy ------------------------------------------

DirectionalLight coloured_light(const glm::vec3& direction, float brightness) {
  return {glm::normalize(direction), glm::vec3(brightness)};
}

// A key light carrying 5/6 of the energy and four lights of 1/24 each (under
// the twentieth that keeps a map at full detail), all from the camera, so
// that every map spans the same extent.
std::vector<DirectionalLight> key_and_dim_lights() {
  std::vector<DirectionalLight> lights(4, coloured_light({0, 0, 1}, 0.05f));
  lights.insert(lights.begin() + 2, coloured_light({0, 0, 1}, 1.0f));
  return lights;
}

TEST(FurShadows, DimLightsGetCoarserMapsTheKeyLightTheRequestedOne) {
  const Strands layer = fur_layer(2000, 10.0f, 0.3f);
  const DepthField field = flat_field(64);
  const std::vector<DirectionalLight> lights = key_and_dim_lights();
  // 32 texels over the scene's ~64 px: 2 px texels, far from the half-pixel floor.
  const FurShadows shadows(layer, field, lights, 32, true);
  const FurShadows alone(layer, field, {lights[2]}, 32, true);
  const FurShadows full(layer, field, lights, 32, true, {}, ShadowDetail::full);
  EXPECT_GT(alone.texel_size(0), 1.5f);
  EXPECT_FLOAT_EQ(shadows.texel_size(2), alone.texel_size(0));  // the key light: the requested resolution
  for (std::size_t l : {0u, 1u, 3u, 4u}) {
    EXPECT_FLOAT_EQ(shadows.texel_size(l), 2.0f * alone.texel_size(0)) << "light " << l;
    EXPECT_FLOAT_EQ(full.texel_size(l), alone.texel_size(0)) << "light " << l;
  }
  // Four maps of a quarter of the texels: about 2/5 of the memory.
  EXPECT_LT(shadows.bytes(), full.bytes() / 2);
  EXPECT_LE(full.bytes(), FurShadows::memory_bound(32, lights.size(), 1));
}

TEST(FurShadows, EqualLightsOfASmallShareAreAllCoarse) {
  // 30 lights of a thirtieth each: under the twentieth, none gets full detail.
  const std::vector<DirectionalLight> lights(30, coloured_light({0, 0, 1}, 1.0f));
  const FurShadows shadows(fur_layer(200, 10.0f, 0.3f), flat_field(64), lights, 32, true);
  const FurShadows alone(fur_layer(200, 10.0f, 0.3f), flat_field(64), {lights[0]}, 32, true);
  for (std::size_t l = 0; l < lights.size(); ++l) EXPECT_FLOAT_EQ(shadows.texel_size(l), 2.0f * alone.texel_size(0));
}

// A dim light's coarser map must shade as the full-detail map does where the
// fur's shadow is smooth: a dense, thin layer (16 strands a square pixel, of
// opacity 0.02) seen by a light from the side. Compared over windows of 4 x 4
// px (two coarse texels a side): within one, the full-detail map itself
// varies by a third from texel to texel, the strands' random placement that
// the coarser map averages out. Over the windows, the full-detail map's
// means spread by 0.019 (one standard deviation).
TEST(FurShadows, DimLightsMapMatchesTheFullDetailOneOnASmoothLayer) {
  const Strands layer = fur_layer(25600, 10.0f, 0.02f);
  const DepthField field = flat_field(64);
  const std::vector<DirectionalLight> lights = {coloured_light({0, 0, 1}, 1.0f),
                                                coloured_light({0.3f, -0.2f, 1.0f}, 0.04f)};
  const FurShadows lod(layer, field, lights, 64, true), full(layer, field, lights, 64, true, {}, ShadowDetail::full);
  ASSERT_FLOAT_EQ(lod.texel_size(1), 2.0f * full.texel_size(1));
  const auto window_mean = [](const FurShadows& shadows, float x0, float y0) {
    double sum = 0.0;
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 8; ++i) sum += shadows.transmittance(1, {x0 + 0.5f * i + 0.25f, y0 + 0.5f * j + 0.25f, 2.0f});
    return sum / 64;
  };
  double sum_full = 0.0, sum_lod = 0.0, worst = 0.0;
  int windows = 0;
  for (float y = 20.0f; y < 44.0f; y += 4.0f)
    for (float x = 20.0f; x < 44.0f; x += 4.0f, ++windows) {
      const double a = window_mean(full, x, y), b = window_mean(lod, x, y);
      sum_full += a, sum_lod += b, worst = std::max(worst, std::abs(a - b));
    }
  std::printf("  under a smooth layer, dim light: full detail %.4f, coarse %.4f, worst 4 px window %.4f\n",
              sum_full / windows, sum_lod / windows, worst);
  EXPECT_GT(sum_full / windows, 0.2);
  EXPECT_LT(sum_full / windows, 0.8);
  // The mean under the whole layer to 0.015: wider texels average the optical
  // depth first, and the light of a mean depth is below the mean of the
  // lights (0.0075 darker here). Each window's to 0.05, under three times the
  // windows' spread: a coarse texel's splats reach 2 px into the neighbouring
  // windows.
  EXPECT_NEAR(sum_lod / windows, sum_full / windows, 0.015);
  EXPECT_LT(worst, 0.05);
}

TEST(FurShadows, CancelStopsTheBuild) {
  std::atomic<bool> cancel{true};
  const Progress progress([](std::string_view, double) {}, &cancel);
  EXPECT_THROW(FurShadows(fur_layer(100, 10.0f, 0.3f), flat_field(64), lights_toward_camera(4), 256, true, progress),
               Cancelled);
}

TEST(FurShadows, ReportsProgressPerLightBatch) {
  std::vector<double> fractions;
  const Progress progress([&](std::string_view, double f) { fractions.push_back(f); }, nullptr);
  const FurShadows shadows(fur_layer(100, 10.0f, 0.3f), flat_field(64), lights_toward_camera(6), 256, true, progress);
  ASSERT_GE(fractions.size(), 2u);
  EXPECT_DOUBLE_EQ(fractions.front(), 0.0);
  EXPECT_DOUBLE_EQ(fractions.back(), 1.0);
}

}  // namespace
}  // namespace fur
