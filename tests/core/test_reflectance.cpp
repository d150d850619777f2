// object_reflectance: the object's own colour without its shading, its
// highlights and the light's colour (fur/reflectance.hpp).

#include <gtest/gtest.h>

#include <cmath>

#include <glm/common.hpp>
#include <glm/vec2.hpp>

#include "albedo/bright_spots.hpp"
#include "albedo/push_pull.hpp"
#include "coloured_scenes.hpp"
#include "fur/add_fur.hpp"
#include "fur/error.hpp"
#include "fur/luminance.hpp"
#include "fur/reflectance.hpp"

namespace fur {
namespace {

const glm::vec3 kOrange(1.0f, 0.55f, 0.2f);

LightSet lights_of(const test::Photo& photo) { return build_lights(photo.rgb, Settings{}.light); }

using test::luminance;

glm::vec3 at(const Image& rgb, int x, int y) { return {rgb.at(x, y, 0), rgb.at(x, y, 1), rgb.at(x, y, 2)}; }

// The mean of `rgb` over the pixels fully inside the mask where `where` holds.
template <typename Where>
glm::vec3 mean_inside(const Image& rgb, const Image& mask, Where where) {
  glm::dvec3 sum(0.0);
  int n = 0;
  for (int y = 0; y < rgb.height; ++y)
    for (int x = 0; x < rgb.width; ++x)
      if (mask.at(x, y) >= 1.0f && where(x, y)) sum += glm::dvec3(at(rgb, x, y)), ++n;
  return glm::vec3(sum / double(n));
}

TEST(IlluminantColor, IsTheLightsSumAtLuminanceOne) {
  LightSet lights{{{glm::vec3(0, 0, 1), glm::vec3(1.0f, 0.5f, 0.25f)}, {glm::vec3(1, 0, 0), glm::vec3(1.0f, 0.5f, 0.25f)}}};
  const float lum = rec709_luminance(2.0f, 1.0f, 0.5f);
  const glm::vec3 c = illuminant_color(lights);
  EXPECT_NEAR(c.r, 2.0f / lum, 1e-5f);
  EXPECT_NEAR(c.g, 1.0f / lum, 1e-5f);
  EXPECT_NEAR(c.b, 0.5f / lum, 1e-5f);
  EXPECT_EQ(illuminant_color(LightSet{}), glm::vec3(1.0f));
  // A channel without light is kept at 1/50 of the strongest.
  const glm::vec3 yellow = illuminant_color(LightSet{{{glm::vec3(0, 0, 1), glm::vec3(1.0f, 1.0f, 0.0f)}}});
  EXPECT_NEAR(yellow.b / yellow.r, 0.02f, 1e-6f);
}

TEST(PushPull, FillsHolesFromTheirSurroundingsAndKeepsWhatIsKnown) {
  Image image(37, 23, 2), weights(37, 23, 1, 1.0f);
  for (int y = 0; y < 23; ++y)
    for (int x = 0; x < 37; ++x) {
      image.at(x, y, 0) = 0.7f, image.at(x, y, 1) = 0.2f;
      if (x > 5 && x < 20 && y > 3 && y < 15) image.at(x, y, 0) = image.at(x, y, 1) = 9.0f, weights.at(x, y) = 0.0f;
    }
  const Image filled = push_pull_fill(image, weights);
  for (int y = 0; y < 23; ++y)
    for (int x = 0; x < 37; ++x) {
      EXPECT_NEAR(filled.at(x, y, 0), 0.7f, 1e-5f);
      EXPECT_NEAR(filled.at(x, y, 1), 0.2f, 1e-5f);
    }
  // Half known: half its own value, half the surroundings'.
  weights.at(30, 10) = 0.5f, image.at(30, 10, 0) = 0.3f;
  EXPECT_NEAR(push_pull_fill(image, weights).at(30, 10, 0), 0.5f * 0.3f + 0.5f * 0.7f, 0.02f);
}

// Highlights grow by the margin into squares (a pixel is a spot when a
// highlight lies within `margin` of it in x and in y), clipped by the frame
// and by the mask: checked against that rule pixel by pixel, on a frame wide
// enough for the column pass's strips of 256 to meet between two highlights.
TEST(BrightSpots, HighlightsGrowByTheMarginIntoSquaresInsideTheMask) {
  const int w = 600, h = 40, margin = 3;
  Image mask(w, h, 1, 1.0f), luminance(w, h, 1, 0.0f), excess(w, h, 1, 0.0f);
  const glm::ivec2 highlights[] = {{0, 0}, {255, 10}, {256, 30}, {400, 20}, {599, 39}};
  for (const glm::ivec2 p : highlights) luminance.at(p.x, p.y) = 1.0f;
  for (int y = 0; y < h; ++y) mask.at(402, y) = 0.0f;
  const Image spots = find_bright_spots(excess, luminance, mask, 0.5f, margin);
  int count = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      bool near = false;
      for (const glm::ivec2 p : highlights) near |= std::abs(p.x - x) <= margin && std::abs(p.y - y) <= margin;
      const float expected = near && x != 402 ? 1.0f : 0.0f;
      ASSERT_EQ(spots.at(x, y), expected) << x << ", " << y;
      count += expected > 0.0f;
    }
  EXPECT_EQ(count, 16 + 49 + 49 + 42 + 16);
}

TEST(ObjectReflectance, WhiteUnderOrangeLightIsWhiteAndUnshaded) {
  const test::Photo photo = test::lit_sphere(160, 120, kOrange, glm::vec3(0.8f));
  const Image r = object_reflectance(photo.rgb, photo.mask, lights_of(photo), DepthSettings{}).color;
  // The photo is orange and shaded from 0.1 to 1 ...
  const glm::vec3 lit = at(photo.rgb, 70, 50), dark = at(photo.rgb, 100, 80);
  ASSERT_GT(lit.r, 2.5f * lit.b);
  ASSERT_GT(luminance(lit), 2.0f * luminance(dark));
  // ... its reflectance white everywhere and far less shaded.
  for (const glm::ivec2 p : {glm::ivec2(70, 50), glm::ivec2(100, 80), glm::ivec2(80, 60), glm::ivec2(60, 75)}) {
    const glm::vec3 c = at(r, p.x, p.y);
    EXPECT_NEAR(c.r / c.g, 1.0f, 0.03f) << p.x << "," << p.y;
    EXPECT_NEAR(c.b / c.g, 1.0f, 0.03f) << p.x << "," << p.y;
  }
  // The Gaussian of a quarter of the radius leaves some of the steepest
  // shading (near the terminator) but takes most of it away.
  const float photo_contrast = std::log(luminance(lit) / luminance(dark));
  EXPECT_LT(std::log(luminance(at(r, 70, 50)) / luminance(at(r, 100, 80))), 0.4f * photo_contrast);
}

TEST(ObjectReflectance, KeepsTheObjectsBrightnessAndItsStripes) {
  const glm::vec3 red(0.6f, 0.12f, 0.08f), cream(0.8f, 0.7f, 0.5f);
  const auto striped = [&](int x, int) { return (x / 8) % 2 ? red : cream; };
  const test::Photo photo = test::lit_sphere(160, 120, glm::vec3(1.0f, 0.9f, 0.8f), striped);
  const Image r = object_reflectance(photo.rgb, photo.mask, lights_of(photo), DepthSettings{}).color;
  const auto on_red = [&](int x, int) { return (x / 8) % 2 == 1 && x % 8 > 1 && x % 8 < 6; };
  const auto on_cream = [&](int x, int) { return (x / 8) % 2 == 0 && x % 8 > 1 && x % 8 < 6; };
  const glm::vec3 fur_red = mean_inside(r, photo.mask, on_red), fur_cream = mean_inside(r, photo.mask, on_cream);
  // The stripes' ratio of brightness and their hues are the albedo's.
  EXPECT_NEAR(luminance(fur_cream) / luminance(fur_red), luminance(cream) / luminance(red), 0.35f);
  EXPECT_GT(fur_red.r, 3.0f * fur_red.g);
  EXPECT_LT(fur_cream.r, 1.4f * fur_cream.g);
  // The object's mean brightness is the photo's.
  const float photo_mean = luminance(test::mean_color(photo.rgb, photo.mask));
  EXPECT_NEAR(luminance(test::mean_color(r, photo.mask)) / photo_mean, 1.0f, 0.2f);
}

TEST(ObjectReflectance, FillsAMirrorReflectionFromItsSurroundings) {
  test::Photo photo = test::lit_sphere(160, 120, glm::vec3(0.9f), glm::vec3(0.25f, 0.3f, 0.4f));
  test::paint_reflection(photo, 62, 45, 14, 9, glm::vec3(1.0f));
  const Image r = object_reflectance(photo.rgb, photo.mask, lights_of(photo), DepthSettings{}).color;
  const glm::vec3 inside = at(r, 69, 49), beside = at(r, 69, 60);
  ASSERT_GT(luminance(at(photo.rgb, 69, 49)), 2.5f * luminance(at(photo.rgb, 69, 60)));
  EXPECT_NEAR(luminance(inside) / luminance(beside), 1.0f, 0.15f);
  EXPECT_NEAR(inside.b / inside.r, beside.b / beside.r, 0.05f);
}

TEST(ObjectReflectance, RefusesMismatchedInputs) {
  const test::Photo photo = test::lit_sphere(40, 30, glm::vec3(1.0f), glm::vec3(0.5f));
  EXPECT_THROW(object_reflectance(photo.rgb, Image(30, 30, 1), LightSet{}, DepthSettings{}), Error);
  EXPECT_THROW(object_reflectance(photo.mask, photo.mask, LightSet{}, DepthSettings{}), Error);
}

TEST(FurColors, PhotoDetailBlendsThePhotoBack) {
  const test::Photo photo = test::lit_sphere(80, 60, kOrange, glm::vec3(0.7f));
  const LightSet lights = lights_of(photo);
  Settings s;
  const Image reflectance = object_reflectance(photo.rgb, photo.mask, lights, s.depth).color;
  EXPECT_EQ(fur_colors(photo.rgb, photo.mask, lights, nullptr, s).from_photo.pixels, reflectance.pixels);
  s.shade.photo_detail = 1.0f;
  const Image detail = fur_colors(photo.rgb, photo.mask, lights, nullptr, s).from_photo;
  for (std::size_t i = 0; i < detail.pixels.size(); ++i) ASSERT_NEAR(detail.pixels[i], photo.rgb.pixels[i], 1e-6f);
  s.shade.photo_detail = 0.25f;
  const Image quarter = fur_colors(photo.rgb, photo.mask, lights, nullptr, s).from_photo;
  EXPECT_NEAR(quarter.at(40, 30, 0), 0.75f * reflectance.at(40, 30, 0) + 0.25f * photo.rgb.at(40, 30, 0), 1e-5f);
}

TEST(FurColors, AColourMapWinsAndColourFromPhotoOffGivesNone) {
  const test::Photo photo = test::lit_sphere(40, 30, glm::vec3(1.0f), glm::vec3(0.5f));
  const Image map(40, 30, 3, 0.3f);
  Settings s;
  EXPECT_EQ(fur_colors(photo.rgb, photo.mask, LightSet{}, &map, s).map(), &map);
  EXPECT_NE(fur_colors(photo.rgb, photo.mask, LightSet{}, nullptr, s).map(), nullptr);
  s.shade.color_from_photo = false;
  EXPECT_EQ(fur_colors(photo.rgb, photo.mask, LightSet{}, nullptr, s).map(), nullptr);
}

}  // namespace
}  // namespace fur
