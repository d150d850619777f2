// The glass material (Khan et al. 2006, thesis section 2.4.3).

#include "fur/glass.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "fur/error.hpp"

namespace fur {
namespace {

// A smooth background (ramps in x and y) with a disc of mask in the middle.
struct Scene {
  Image photo, mask;
  explicit Scene(int size, float radius) : photo(size, size, 3), mask(size, size, 1, 0.0f) {
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        photo.at(x, y, 0) = 0.2f + 0.5f * x / size;
        photo.at(x, y, 1) = 0.3f + 0.4f * y / size;
        photo.at(x, y, 2) = 0.5f;
        const float dx = x + 0.5f - size / 2.0f, dy = y + 0.5f - size / 2.0f;
        if (dx * dx + dy * dy < radius * radius) mask.at(x, y) = 1.0f;
      }
  }
};

GlassSettings clear_glass() {
  GlassSettings g;
  g.glass_refraction = 0.0f;
  g.glass_blur = 0.0f;
  g.glass_highlights = false;
  return g;
}

TEST(FillBehind, MirrorsTheRowAcrossTheHoleWithoutASeam) {
  const Scene scene(64, 20.0f);
  const Image fill = fill_behind_object(scene.photo, scene.mask);
  for (int y = 0; y < 64; ++y) {
    int a = -1, b = -1;
    for (int x = 0; x < 64; ++x)
      if (scene.mask.at(x, y) > 0.0f) b = x, a = a < 0 ? x : a;
    if (a < 0) {  // no hole in the row: the photo as it is
      for (int x = 0; x < 64; ++x) ASSERT_EQ(fill.at(x, y, 0), scene.photo.at(x, y, 0));
      continue;
    }
    // At each end of the span the fill continues the photo beside it: it
    // differs from its neighbour outside by no more than the photo's own
    // steps do (0.5 / 64 a pixel in red).
    EXPECT_NEAR(fill.at(a, y, 0), scene.photo.at(a - 1, y, 0), 2.0f * 0.5f / 64) << y;
    EXPECT_NEAR(fill.at(b, y, 0), scene.photo.at(b + 1, y, 0), 2.0f * 0.5f / 64) << y;
    // The green ramp runs along y only: a horizontal mirror keeps it exactly.
    for (int x = a; x <= b; ++x) ASSERT_NEAR(fill.at(x, y, 1), scene.photo.at(x, y, 1), 1e-6f);
  }
}

TEST(FillBehind, NeedsSomeBackground) {
  EXPECT_THROW(fill_behind_object(Image(8, 8, 3), Image(8, 8, 1, 1.0f)), Error);
  EXPECT_THROW(fill_behind_object(Image(8, 8, 3), Image(9, 8, 1, 0.0f)), Error);
}

TEST(Glass, WithoutRefractionOrBlurTheObjectShowsTheFill) {
  const Scene scene(64, 20.0f);
  const Image fill = fill_behind_object(scene.photo, scene.mask);
  const Image glass = glass_layer(scene.photo, scene.mask, Image(64, 64, 1, 3.0f), clear_glass());
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const bool inside = scene.mask.at(x, y) > 0.0f;
      ASSERT_EQ(glass.at(x, y, 3), inside ? 1.0f : 0.0f);
      if (!inside) continue;
      for (int c = 0; c < 3; ++c) ASSERT_NEAR(glass.at(x, y, c), fill.at(x, y, c), 1e-6f) << x << "," << y;
    }
}

// Vertical stripes behind a plane whose depth rises 0.1 a pixel to the right:
// with s = 30 every glass pixel shows the fill 3 pixels to its right, so the
// stripes move 3 pixels left, against the gradient.
TEST(Glass, RefractionShiftsTheBackgroundByTheSlopeTimesTheStrength) {
  const int size = 96;
  Image photo(size, size, 3), mask(size, size, 1, 0.0f), depth(size, size, 1);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const float stripe = (x / 4) % 2 ? 0.9f : 0.1f;
      for (int c = 0; c < 3; ++c) photo.at(x, y, c) = stripe;
      mask.at(x, y) = x >= 32 && x < 64 && y >= 32 && y < 64 ? 1.0f : 0.0f;
      depth.at(x, y) = 0.1f * x;
    }
  GlassSettings g = clear_glass();
  g.glass_refraction = 30.0f;
  const Image fill = fill_behind_object(photo, mask);
  const Image glass = glass_layer(photo, mask, depth, g);
  for (int y = 32; y < 64; ++y)
    for (int x = 32; x < 64; ++x) ASSERT_NEAR(glass.at(x, y, 0), fill.at(x + 3, y, 0), 1e-4f) << x << "," << y;
  // And twice the strength, twice the shift.
  g.glass_refraction = 60.0f;
  const Image twice = glass_layer(photo, mask, depth, g);
  for (int x = 32; x < 64; ++x) ASSERT_NEAR(twice.at(x, 40, 0), fill.at(x + 6, 40, 0), 1e-4f) << x;
}

TEST(Glass, BlurMakesItFrosted) {
  const int size = 64;
  Image photo(size, size, 3), mask(size, size, 1, 0.0f);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      for (int c = 0; c < 3; ++c) photo.at(x, y, c) = (x / 2) % 2 ? 1.0f : 0.0f;
      mask.at(x, y) = x >= 16 && x < 48 && y >= 16 && y < 48 ? 1.0f : 0.0f;
    }
  GlassSettings g = clear_glass();
  const auto contrast = [&](const Image& glass, int from, int to) {
    float lo = 1.0f, hi = 0.0f;
    for (int x = from; x < to; ++x) lo = std::min(lo, glass.at(x, 32, 0)), hi = std::max(hi, glass.at(x, 32, 0));
    return hi - lo;
  };
  // Clear, the mirrored stripes show (crisp near the span's ends, where one
  // mirror dominates the blend).
  const Image clear = glass_layer(photo, mask, Image(size, size, 1), g);
  EXPECT_GT(contrast(clear, 17, 23), 0.7f);
  g.glass_blur = 0.05f;  // sigma 3.2 pixels: the 4-pixel stripes all but vanish
  const Image frosted = glass_layer(photo, mask, Image(size, size, 1), g);
  EXPECT_LT(contrast(frosted, 17, 23), 0.15f);
  EXPECT_LT(contrast(frosted, 24, 40), 0.05f);
}

// A dull grey object with a small, much brighter highlight: the highlight
// shows in the glass where it was; the rest of the object is see-through.
TEST(Glass, HighlightsStayWhereTheyWere) {
  const int size = 64;
  Image photo(size, size, 3), mask(size, size, 1, 0.0f);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const bool inside = x >= 16 && x < 48 && y >= 16 && y < 48;
      const bool highlight = x >= 24 && x < 28 && y >= 24 && y < 28;
      const float grey = inside ? 0.2f + 0.1f * ((x * 7 + y * 3) % 5) / 4.0f : 0.6f;
      for (int c = 0; c < 3; ++c) photo.at(x, y, c) = highlight ? 8.0f : grey;
      mask.at(x, y) = inside ? 1.0f : 0.0f;
    }
  GlassSettings g = clear_glass();
  g.glass_highlights = true;
  const Image glass = glass_layer(photo, mask, Image(size, size, 1), g);
  for (int y = 24; y < 28; ++y)
    for (int x = 24; x < 28; ++x) EXPECT_NEAR(glass.at(x, y, 0), 8.0f, 1e-3f) << x << "," << y;
  EXPECT_NEAR(glass.at(40, 40, 0), 0.6f, 1e-3f);  // elsewhere the background shows through
  g.glass_highlights = false;
  EXPECT_NEAR(glass_layer(photo, mask, Image(size, size, 1), g).at(25, 25, 0), 0.6f, 1e-3f);
}

TEST(Glass, TintColoursWhatShowsThrough) {
  const Scene scene(32, 8.0f);
  GlassSettings g = clear_glass();
  g.glass_tint_r = 0.5f, g.glass_tint_g = 1.0f, g.glass_tint_b = 0.25f;
  const Image plain = glass_layer(scene.photo, scene.mask, Image(32, 32, 1), clear_glass());
  const Image tinted = glass_layer(scene.photo, scene.mask, Image(32, 32, 1), g);
  EXPECT_NEAR(tinted.at(16, 16, 0), 0.5f * plain.at(16, 16, 0), 1e-6f);
  EXPECT_NEAR(tinted.at(16, 16, 1), plain.at(16, 16, 1), 1e-6f);
  EXPECT_NEAR(tinted.at(16, 16, 2), 0.25f * plain.at(16, 16, 2), 1e-6f);
}

TEST(Glass, WholeEditRecoversTheDepthAndRefracts) {
  const Scene scene(64, 20.0f);
  Settings settings;
  const Image glass = make_glass(scene.photo, scene.mask, settings);
  const Image fill = fill_behind_object(scene.photo, scene.mask);
  // A dome bends the view: away from its centre the glass is not the fill.
  double differs = 0.0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      if (scene.mask.at(x, y) > 0.0f) differs += std::abs(glass.at(x, y, 0) - fill.at(x, y, 0));
  EXPECT_GT(differs, 1.0);
  EXPECT_EQ(glass.at(2, 2, 3), 0.0f);
}

}  // namespace
}  // namespace fur
