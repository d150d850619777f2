// The lights: the photo on the hemisphere (thesis eqs. 4.38, 4.39), the median
// cut into directional lights, the test light and the light probe.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <tbb/global_control.h>

#include "fur/lights.hpp"
#include "fur/luminance.hpp"

namespace fur {
namespace {

constexpr double pi = std::numbers::pi;

// ---- Pictures --------------------------------------------------------------

// A deterministic "random-ish" LDR value in [0, 1].
float hashed_value(int x, int y, int c) {
  uint32_t h = uint32_t(x) * 2654435761u ^ uint32_t(y) * 40503u ^ uint32_t(c + 1) * 97u;
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  return (h & 1023) / 1023.0f;
}

// Smooth light from the upper left plus noise, each channel its own.
Image ldr_photo(int width, int height) {
  Image photo(width, height, 3);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < 3; ++c) {
        float ramp = 1.0f - 0.5f * (float(x) / width + float(y) / height);
        photo.at(x, y, c) = 0.6f * ramp * (0.5f + 0.3f * c) + 0.4f * hashed_value(x, y, c);
      }
  return photo;
}

Image photo_with_spot(int width, int height, int spot_x, int spot_y, int spot_half, float value) {
  Image photo(width, height, 3, 0.0f);
  for (int y = spot_y - spot_half; y <= spot_y + spot_half; ++y)
    for (int x = spot_x - spot_half; x <= spot_x + spot_half; ++x)
      for (int c = 0; c < 3; ++c) photo.at(x, y, c) = value;
  return photo;
}

// ---- What the thesis says, computed here independently ---------------------

struct Disc {
  double centre_x, centre_y, radius;
};

Disc photo_disc(const Image& photo) {
  return {0.5 * photo.width, 0.5 * photo.height, 0.5 * std::min(photo.width, photo.height)};
}

// Eq. 4.38 at pixel centres.
glm::dvec2 normalized(const Disc& disc, double x, double y) {
  return {(x + 0.5 - disc.centre_x) / disc.radius, (y + 0.5 - disc.centre_y) / disc.radius};
}

// Eq. 4.39, normalised.
glm::dvec3 mapped_direction(const Image& photo, double x, double y) {
  const glm::dvec2 n = normalized(photo_disc(photo), x, y);
  return glm::normalize(glm::dvec3(n.x, n.y, 1.0 - glm::length(n)));
}

glm::dvec3 disc_mean_rgb(const Image& photo) {
  const Disc disc = photo_disc(photo);
  glm::dvec3 sum(0.0);
  long long count = 0;
  for (int y = 0; y < photo.height; ++y)
    for (int x = 0; x < photo.width; ++x) {
      const glm::dvec2 n = normalized(disc, x, y);
      if (glm::dot(n, n) > 1.0) continue;
      sum += glm::dvec3(photo.at(x, y, 0), photo.at(x, y, 1), photo.at(x, y, 2));
      ++count;
    }
  return sum / double(count);
}

// The probe's integral over the sphere: its pixels times their solid angles.
glm::dvec3 probe_integral(const Image& probe) {
  glm::dvec3 sum(0.0);
  for (int y = 0; y < probe.height; ++y) {
    const double solid_angle =
        (2 * pi / probe.width) * (pi / probe.height) * std::sin(pi * (y + 0.5) / probe.height);
    for (int x = 0; x < probe.width; ++x)
      sum += solid_angle * glm::dvec3(probe.at(x, y, 0), probe.at(x, y, 1), probe.at(x, y, 2));
  }
  return sum;
}

// ---- Looking at the lights ---------------------------------------------------

glm::dvec3 color_sum(const LightSet& set) {
  glm::dvec3 sum(0.0);
  for (const DirectionalLight& light : set.lights) sum += glm::dvec3(light.color);
  return sum;
}

// Rec. 709 luminance: what the sampling orders its lights by.
double brightness(const DirectionalLight& light) {
  return rec709_luminance(light.color.r, light.color.g, light.color.b);
}

const DirectionalLight& strongest(const LightSet& set) {
  return *std::max_element(set.lights.begin(), set.lights.end(),
                           [](const auto& a, const auto& b) { return brightness(a) < brightness(b); });
}

double degrees_between(const glm::dvec3& a, const glm::dvec3& b) {
  const double c = glm::dot(glm::normalize(a), glm::normalize(b));
  return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / pi;
}

void expect_within_percent(const glm::dvec3& actual, const glm::dvec3& expected, double percent) {
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(actual[c], expected[c], percent / 100.0 * std::abs(expected[c])) << "channel " << c;
}

void expect_well_formed(const LightSet& set) {
  for (const DirectionalLight& light : set.lights) {
    EXPECT_NEAR(glm::length(light.direction), 1.0f, 1e-5f);
    for (int c = 0; c < 3; ++c) {
      EXPECT_TRUE(std::isfinite(light.color[c]));
      EXPECT_GE(light.color[c], 0.0f);
    }
  }
}

LightSettings with_count(int count) {
  LightSettings s;
  s.light_count = count;
  return s;
}

// ---- The photo on the hemisphere (4.38, 4.39) --------------------------------

// The spot is 5 x 5 pixels: one light takes all of it, at its centre's
// direction; more lights may cut it up, each piece no farther off than the
// spot's corner pixels are.
TEST(PhotoLights, SpotInTheUpperLeftIsALightFromTheUpperLeftFront) {
  const int spot_x = 60, spot_y = 40, half = 2;
  const Image photo = photo_with_spot(200, 150, spot_x, spot_y, half, 50.0f);
  const glm::dvec3 expected = mapped_direction(photo, spot_x, spot_y);
  double spot_spread = 0.0;
  for (int dy : {-half, half})
    for (int dx : {-half, half})
      spot_spread = std::max(
          spot_spread, degrees_between(mapped_direction(photo, spot_x + dx, spot_y + dy), expected));
  ASSERT_LT(spot_spread, 4.0);
  for (int count : {0, 1, 16}) {
    SCOPED_TRACE(count);
    const LightSet set = build_lights(photo, with_count(count), nullptr);
    ASSERT_FALSE(set.lights.empty());
    const glm::dvec3 d(strongest(set).direction);
    EXPECT_LT(d.x, 0.0);
    EXPECT_LT(d.y, 0.0);
    EXPECT_GT(d.z, 0.0);
    EXPECT_LT(degrees_between(d, expected), count == 16 ? spot_spread + 0.1 : 0.1);
  }
}

TEST(PhotoLights, CentreOfThePhotoIsALightFromTheCamera) {
  const Image photo = photo_with_spot(101, 101, 50, 50, 0, 10.0f);
  const LightSet set = build_lights(photo, LightSettings{}, nullptr);
  ASSERT_EQ(set.lights.size(), 1u);
  EXPECT_LT(degrees_between(glm::dvec3(set.lights[0].direction), {0, 0, 1}), 0.1);
}

TEST(PhotoLights, PixelsOutsideTheDiscAreNotUsed) {
  Image photo(300, 100, 3, 0.0f);
  for (int c = 0; c < 3; ++c) photo.at(10, 50, c) = 100.0f;  // far left of the centred disc
  EXPECT_TRUE(build_lights(photo, LightSettings{}, nullptr).lights.empty());
}

// ---- Energy --------------------------------------------------------------------

TEST(PhotoLights, ColoursSumToPiTimesTheDiscsMeanRgb) {
  const Image photo = ldr_photo(257, 193);
  const glm::dvec3 expected = pi * disc_mean_rgb(photo);
  for (int count : {0, 1, 9, 200}) {
    SCOPED_TRACE(count);
    expect_within_percent(color_sum(build_lights(photo, with_count(count), nullptr)), expected, 2.0);
  }
  LightSettings doubled = with_count(32);
  doubled.intensity = 2.0f;
  expect_within_percent(color_sum(build_lights(photo, doubled, nullptr)), 2.0 * expected, 2.0);
}

TEST(PhotoLights, UniformPhotoGivesPiTimesItsRadiance) {
  const Image grey(120, 80, 3, 0.25f);
  expect_within_percent(color_sum(build_lights(grey, with_count(20), nullptr)),
                        glm::dvec3(pi * 0.25), 0.01);
}

// ---- How many lights --------------------------------------------------------

TEST(PhotoLights, LightCountGivesExactlyThatMany) {
  const Image photo = ldr_photo(160, 120);
  for (int count : {1, 2, 7, 100, 1024})
    EXPECT_EQ(build_lights(photo, with_count(count), nullptr).lights.size(), std::size_t(count));
}

TEST(PhotoLights, MagnitudeGivesManyLightsForFlatLight) {
  LightSettings s;
  s.magnitude = 50.0f;
  // mean = max: the rule asks for exactly `magnitude` lights.
  EXPECT_EQ(build_lights(Image(128, 96, 3, 0.5f), s, nullptr).lights.size(), 50u);
}

TEST(PhotoLights, MagnitudeGivesFewLightsForOneSpot) {
  LightSettings s;
  s.magnitude = 100.0f;
  const LightSet set = build_lights(photo_with_spot(200, 150, 60, 40, 2, 50.0f), s, nullptr);
  EXPECT_GE(set.lights.size(), 1u);
  EXPECT_LE(set.lights.size(), 3u);
}

TEST(PhotoLights, MagnitudeIsClampedToAtLeastOneLight) {
  LightSettings s;
  s.magnitude = 0.0f;
  EXPECT_EQ(build_lights(ldr_photo(64, 64), s, nullptr).lights.size(), 1u);
}

TEST(PhotoLights, StrongestLightComesFirst) {
  const LightSet set = build_lights(ldr_photo(160, 120), with_count(40), nullptr);
  for (std::size_t i = 1; i < set.lights.size(); ++i)
    EXPECT_GE(brightness(set.lights[i - 1]) * 1.0001, brightness(set.lights[i]));
}

// ---- Test light --------------------------------------------------------------

TEST(TestLight, DefaultShinesFromTheCameraIntoTheScene) {
  const Image photo = ldr_photo(64, 48);
  LightSettings s = with_count(5);
  s.test_light = true;
  s.test_light_r = 0.2f;
  s.test_light_g = 0.4f;
  s.test_light_b = 0.6f;
  s.intensity = 1.5f;
  const LightSet set = build_lights(photo, s, nullptr);
  ASSERT_EQ(set.lights.size(), 6u);
  const DirectionalLight& test = set.lights.back();
  EXPECT_NEAR(test.direction.x, 0.0f, 1e-6f);
  EXPECT_NEAR(test.direction.y, 0.0f, 1e-6f);
  EXPECT_NEAR(test.direction.z, 1.0f, 1e-6f);
  EXPECT_NEAR(test.color.r, 0.3f, 1e-6f);
  EXPECT_NEAR(test.color.g, 0.6f, 1e-6f);
  EXPECT_NEAR(test.color.b, 0.9f, 1e-6f);
}

TEST(TestLight, DirectionIsNormalisedAndNegated) {
  LightSettings s;
  s.test_light = true;
  s.test_light_x = 3.0f;
  s.test_light_y = -3.0f;
  s.test_light_z = 0.0f;
  const LightSet set = build_lights(Image(32, 32, 3, 0.0f), s, nullptr);
  ASSERT_EQ(set.lights.size(), 1u);  // a black photo: the test light alone
  EXPECT_LT(degrees_between(glm::dvec3(set.lights[0].direction), {-1, 1, 0}), 1e-3);
  EXPECT_NEAR(glm::length(set.lights[0].direction), 1.0f, 1e-6f);
}

TEST(TestLight, ZeroDirectionGivesNoNan) {
  LightSettings s;
  s.test_light = true;
  s.test_light_z = 0.0f;
  const LightSet set = build_lights(Image(32, 32, 3, 0.0f), s, nullptr);
  ASSERT_EQ(set.lights.size(), 1u);
  expect_well_formed(set);
}

// ---- Light probe ---------------------------------------------------------------

Image dim_probe(int width, int height, float value) { return Image(width, height, 3, value); }

void light_probe_pixel(Image& probe, int x, int y, float value) {
  for (int c = 0; c < 3; ++c) probe.at(x, y, c) = value;
}

TEST(ProbeLights, BrightPixelAtTheCentreIsALightFromTheCamera) {
  Image probe = dim_probe(256, 128, 0.01f);
  light_probe_pixel(probe, 128, 64, 5000.0f);  // phi, theta just past pi, pi / 2
  const LightSet set = build_lights(ldr_photo(32, 32), with_count(8), &probe);
  const glm::dvec3 d(strongest(set).direction);
  EXPECT_GT(d.z, 0.99);
  EXPECT_LT(degrees_between(d, {0, 0, 1}), 2.0);
}

// The rest of the convention: a quarter in from the left is +x, the top is up (-y).
TEST(ProbeLights, QuarterFromTheLeftIsPlusXAndTheTopIsUp) {
  Image probe = dim_probe(256, 128, 0.0f);
  light_probe_pixel(probe, 63, 63, 1000.0f);
  LightSet set = build_lights(Image(), with_count(1), &probe);
  ASSERT_EQ(set.lights.size(), 1u);
  EXPECT_LT(degrees_between(glm::dvec3(set.lights[0].direction), {1, 0, 0}), 2.0);

  probe = dim_probe(256, 128, 0.0f);
  light_probe_pixel(probe, 10, 0, 1000.0f);
  set = build_lights(Image(), with_count(1), &probe);
  ASSERT_EQ(set.lights.size(), 1u);
  EXPECT_LT(set.lights[0].direction.y, -0.99f);
}

TEST(ProbeLights, ColoursSumToTheProbesIntegral) {
  Image probe(200, 100, 3);
  for (int y = 0; y < probe.height; ++y)
    for (int x = 0; x < probe.width; ++x)
      for (int c = 0; c < 3; ++c)
        probe.at(x, y, c) = 0.1f + 3.0f * hashed_value(x, y, c) * hashed_value(y, x, c);
  light_probe_pixel(probe, 150, 20, 800.0f);
  const glm::dvec3 expected = probe_integral(probe);
  for (int count : {0, 1, 64, 1024}) {
    SCOPED_TRACE(count);
    expect_within_percent(color_sum(build_lights(Image(), with_count(count), &probe)), expected, 2.0);
  }
}

TEST(ProbeLights, UniformProbeSumsToFourPiTimesItsRadiance) {
  const Image probe = dim_probe(128, 64, 0.5f);
  expect_within_percent(color_sum(build_lights(Image(), with_count(100), &probe)),
                        glm::dvec3(4 * pi * 0.5), 2.0);
}

TEST(ProbeLights, ProbeOverridesThePhoto) {
  Image probe = dim_probe(64, 32, 0.0f);
  light_probe_pixel(probe, 32, 16, 100.0f);
  const LightSet set = build_lights(photo_with_spot(64, 64, 10, 10, 1, 1000.0f), with_count(4), &probe);
  ASSERT_EQ(set.lights.size(), 1u);  // the probe has one lit pixel; the photo is ignored
  EXPECT_GT(set.lights[0].direction.z, 0.99f);
}

// ---- Robustness ---------------------------------------------------------------

TEST(Robustness, BlackPhotoGivesNoImageLights) {
  for (int count : {0, 1, 64}) {
    const LightSet set = build_lights(Image(640, 480, 3, 0.0f), with_count(count), nullptr);
    EXPECT_TRUE(set.lights.empty());
  }
  const Image black_probe = dim_probe(64, 32, 0.0f);
  EXPECT_TRUE(build_lights(Image(), LightSettings{}, &black_probe).lights.empty());
  EXPECT_TRUE(build_lights(Image(), LightSettings{}, nullptr).lights.empty());
}

TEST(Robustness, EveryLightIsWellFormed) {
  Image photo = ldr_photo(211, 157);
  photo.at(100, 80, 1) = std::numeric_limits<float>::quiet_NaN();
  photo.at(101, 80, 2) = std::numeric_limits<float>::infinity();
  photo.at(102, 80, 0) = -5.0f;
  for (int count : {0, 1, 50, 1024}) expect_well_formed(build_lights(photo, with_count(count), nullptr));
  expect_well_formed(build_lights(Image(1, 1, 3, 1.0f), with_count(4), nullptr));
  expect_well_formed(build_lights(Image(1, 7, 1, 1.0f), with_count(4), nullptr));
  Image probe = dim_probe(90, 30, 0.2f);
  light_probe_pixel(probe, 3, 29, 50.0f);
  expect_well_formed(build_lights(Image(), with_count(300), &probe));
}

bool same_lights(const LightSet& a, const LightSet& b) {
  if (a.lights.size() != b.lights.size()) return false;
  for (std::size_t i = 0; i < a.lights.size(); ++i)
    if (a.lights[i].direction != b.lights[i].direction || a.lights[i].color != b.lights[i].color)
      return false;
  return true;
}

TEST(Robustness, SameResultTwiceAndOnAnyNumberOfThreads) {
  const Image photo = ldr_photo(640, 480);
  Image probe(512, 256, 3);
  for (int y = 0; y < probe.height; ++y)
    for (int x = 0; x < probe.width; ++x)
      for (int c = 0; c < 3; ++c) probe.at(x, y, c) = 10.0f * hashed_value(x, y, c);
  const LightSet photo_lights = build_lights(photo, with_count(300), nullptr);
  const LightSet probe_lights = build_lights(photo, with_count(300), &probe);
  EXPECT_TRUE(same_lights(photo_lights, build_lights(photo, with_count(300), nullptr)));
  tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
  EXPECT_TRUE(same_lights(photo_lights, build_lights(photo, with_count(300), nullptr)));
  EXPECT_TRUE(same_lights(probe_lights, build_lights(photo, with_count(300), &probe)));
}

}  // namespace
}  // namespace fur
