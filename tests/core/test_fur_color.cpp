// The fur's colour on photos under coloured light, with mirror reflections
// and with stripes: the whole job at the default settings, measured as the
// issue measures it.

#include <gtest/gtest.h>

#include <cmath>

#include "coloured_scenes.hpp"
#include "fur/add_fur.hpp"

namespace fur {
namespace {

constexpr int kWidth = 240, kHeight = 180;
const glm::vec3 kOrange(1.0f, 0.55f, 0.2f);

// The defaults, with fewer strands and samples so that the tests are quick:
// neither changes the fur's colour.
Settings defaults() {
  Settings s;
  s.grow.hair_density = 1.5e5f;
  s.render.samples = 4;
  return s;
}

struct Furred {
  FurResult result;
  Image composite;
};

using test::luminance;

Furred add_fur_to(const test::Photo& photo, const Settings& settings) {
  const FurMaps maps;
  const FurJob job{.photo = photo.rgb, .mask = photo.mask, .maps = maps, .settings = settings};
  Furred f{add_fur(job), {}};
  f.composite = composite_result(job, f.result, photo.rgb);
  return f;
}

// The fur's mean colour (alpha-weighted over the object) against the object's.
double fur_delta_e(const test::Photo& photo, const Settings& settings) {
  const FurLayer& layer = add_fur_to(photo, settings).result.layer;
  return test::delta_e_at_equal_luminance(test::mean_color(photo.rgb, photo.mask),
                                          test::mean_color(layer.rgba, photo.mask, &layer.coverage));
}

class FurColorUnderColouredLight : public testing::TestWithParam<LightingModel> {};

TEST_P(FurColorUnderColouredLight, IsTheObjectsColourInThePhoto) {
  Settings s = defaults();
  s.shade.lighting_model = GetParam();
  for (const glm::vec3 albedo : {glm::vec3(0.85f), glm::vec3(0.35f)}) {
    const test::Photo photo = test::lit_sphere(kWidth, kHeight, kOrange, albedo);
    EXPECT_LT(fur_delta_e(photo, s), 5.0) << "albedo " << albedo.r;
  }
}

INSTANTIATE_TEST_SUITE_P(EveryLightingModel, FurColorUnderColouredLight, testing::Values(LightingModel::KajiyaKay, LightingModel::Marschner,
                                                                                   LightingModel::PhysicallyBased));

TEST(FurColor, TheOldWayCountedTheLightTwice) {
  // The photo's colours blended back in full: the orange light tints twice,
  // which the measure above sees (so it can fail).
  Settings s = defaults();
  s.shade.photo_detail = 1.0f;
  const test::Photo photo = test::lit_sphere(kWidth, kHeight, kOrange, glm::vec3(0.85f));
  EXPECT_GT(fur_delta_e(photo, s), 10.0);
}

TEST(FurColor, IsAsBrightAsTheObjectWithAutoIntensity) {
  const test::Photo photo = test::lit_sphere(kWidth, kHeight, kOrange, glm::vec3(0.35f));
  const FurResult r = add_fur_to(photo, defaults()).result;
  const float fur = luminance(test::mean_color(r.layer.rgba, photo.mask, &r.layer.coverage));
  EXPECT_NEAR(fur / luminance(test::mean_color(photo.rgb, photo.mask, &r.layer.coverage)), 1.0f, 0.05f);
}

TEST(FurColor, DoesNotCopyAMirrorReflection) {
  test::Photo photo = test::lit_sphere(kWidth, kHeight, glm::vec3(0.9f, 0.85f, 0.8f), glm::vec3(0.2f, 0.22f, 0.25f));
  test::paint_reflection(photo, 95, 62, 18, 12, glm::vec3(1.0f));
  test::paint_reflection(photo, 116, 62, 6, 12, glm::vec3(1.0f));
  const double before = test::highlight_log_contrast(photo.rgb, photo.rgb, photo.mask);
  ASSERT_GT(before, 1.0);
  const Image composite = add_fur_to(photo, defaults()).composite;
  EXPECT_LT(test::highlight_log_contrast(composite, photo.rgb, photo.mask), 0.2 * before);
}

TEST(FurColor, KeepsTheObjectsStripes) {
  const glm::vec3 red(0.6f, 0.12f, 0.08f), cream(0.8f, 0.7f, 0.5f);
  const auto red_stripe = [](int x) { return (x / 12) % 2 == 1; };
  const test::Photo photo = test::lit_sphere(kWidth, kHeight, glm::vec3(1.0f),
                                             [&](int x, int) { return red_stripe(x) ? red : cream; });
  const FurLayer layer = add_fur_to(photo, defaults()).result.layer;
  // Each stripe's middle third, where the fur over it grew from it.
  Image on_red = photo.mask, on_cream = photo.mask;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const bool middle = x % 12 >= 4 && x % 12 < 8;
      on_red.at(x, y) *= middle && red_stripe(x);
      on_cream.at(x, y) *= middle && !red_stripe(x);
    }
  const glm::vec3 fur_red = test::mean_color(layer.rgba, on_red, &layer.coverage);
  const glm::vec3 fur_cream = test::mean_color(layer.rgba, on_cream, &layer.coverage);
  EXPECT_GT(test::delta_e_at_equal_luminance(fur_cream, fur_red), 25.0);
  EXPECT_GT(fur_red.r, 2.0f * fur_red.g);
  EXPECT_LT(fur_cream.r, 1.5f * fur_cream.g);
}

TEST(FurColor, AColourMapWins) {
  const test::Photo photo = test::lit_sphere(kWidth, kHeight, kOrange, glm::vec3(0.85f));
  Image map(kWidth, kHeight, 3, 0.1f);
  for (std::size_t i = 0; i < map.pixel_count(); ++i) map.pixels[3 * i + 1] = 0.8f;
  const FurMaps maps;
  const FurJob job{.photo = photo.rgb, .mask = photo.mask, .maps = maps, .settings = defaults(), .color_map = &map};
  const FurResult r = add_fur(job);
  EXPECT_TRUE(r.photo_colors.empty());
  const glm::vec3 fur = test::mean_color(r.layer.rgba, photo.mask, &r.layer.coverage);
  EXPECT_GT(fur.g, 2.0f * fur.r);  // green fur, though the light is orange
}

}  // namespace
}  // namespace fur
