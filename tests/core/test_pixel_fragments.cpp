// PixelCompositor: a pixel's fragments, each with the mask of the samples it
// covers, sorted nearest first and composited front to back per sample; a
// sample closed to everything behind the fragment that made it opaque.

#include "render/pixel_fragments.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace fur {
namespace {

using Fragment = PixelFragment<1>;

const glm::vec3 kRed(1, 0, 0), kGreen(0, 1, 0), kBlue(0, 0, 1), kWhite(1, 1, 1);

Fragment fragment(float z, float alpha, glm::vec3 color, std::uint64_t covers) {
  Fragment f{};
  f.covers.words[0] = covers;
  f.z = z, f.alpha = alpha, f.color = alpha * color;
  return f;
}

PixelValue composite(const std::vector<Fragment>& fragments, int samples) {
  PixelCompositor compositor;
  return compositor.composite(std::span<const Fragment>(fragments), samples);
}

TEST(PixelFragments, CompositesNearestFirstWhateverTheArrivalOrder) {
  // Nearest (greatest z) first: red 4, green 3, blue 2, white 1; each lets
  // half through, each covers the pixel's one sample.
  const PixelValue v = composite({fragment(2, 0.5f, kBlue, 1), fragment(4, 0.5f, kRed, 1),
                                  fragment(1, 0.5f, kWhite, 1), fragment(3, 0.5f, kGreen, 1)},
                                 1);
  // By hand: shares 1/2, 1/4, 1/8, 1/16 of red, green, blue, white.
  EXPECT_FLOAT_EQ(v.color.r, 0.5f + 0.0625f);
  EXPECT_FLOAT_EQ(v.color.g, 0.25f + 0.0625f);
  EXPECT_FLOAT_EQ(v.color.b, 0.125f + 0.0625f);
  EXPECT_FLOAT_EQ(v.alpha, 1.0f - 0.0625f);
  EXPECT_EQ(v.z, 4.0f);  // the nearest fragment's height
}

TEST(PixelFragments, EmptyPixelIsTransparent) {
  const PixelValue v = composite({}, 16);
  EXPECT_EQ(v.alpha, 0.0f);
  EXPECT_EQ(v.color, glm::vec3(0.0f));
  EXPECT_EQ(v.z, 0.0f);
}

// Each sample sees only the fragments that cover it: the pixel is the mean.
TEST(PixelFragments, MasksSayWhichSamplesAFragmentReaches) {
  // Four samples: red covers samples 0 and 1 at opacity 1, green 1, 2 and 3
  // behind it at 0.5.
  const PixelValue v = composite({fragment(1, 0.5f, kGreen, 0b1110), fragment(2, 1.0f, kRed, 0b0011)}, 4);
  EXPECT_FLOAT_EQ(v.color.r, 2.0f / 4);         // samples 0 and 1
  EXPECT_FLOAT_EQ(v.color.g, 2 * 0.5f / 4);     // samples 2 and 3 (1 is behind red)
  EXPECT_FLOAT_EQ(v.alpha, (1 + 1 + 0.5f + 0.5f) / 4);
  EXPECT_EQ(v.z, 2.0f);
  // Samples beyond the pixel's count are not counted, even if a mask has them.
  const PixelValue w = composite({fragment(1, 1.0f, kWhite, ~std::uint64_t(0))}, 2);
  EXPECT_FLOAT_EQ(w.alpha, 1.0f);
  EXPECT_FLOAT_EQ(w.color.g, 1.0f);
}

TEST(PixelFragments, SampleClosesBehindTheFragmentThatMakesItOpaque) {
  // 0.95, then 0.99 behind it: 0.05 * 0.01 = 5e-4 left, opaque; blue behind
  // that is dropped, though its colour would still add 5e-4 * 0.5.
  const PixelValue v = composite({fragment(5, 0.95f, kRed, 1), fragment(4, 0.99f, kGreen, 1),
                                  fragment(3, 0.5f, kBlue, 1)},
                                 1);
  EXPECT_EQ(v.color.b, 0.0f);
  EXPECT_FLOAT_EQ(v.color.g, 0.05f * 0.99f);
  EXPECT_FLOAT_EQ(v.alpha, 1.0f - 0.05f * 0.01f);
  // Fragments that reach no open sample do not set the pixel's height.
  const PixelValue w = composite({fragment(5, 1.0f, kRed, 1), fragment(6, 0.5f, kBlue, 0)}, 1);
  EXPECT_EQ(w.z, 5.0f);
}

// Equal heights keep the order they came in, so the result does not depend
// on how the sort breaks ties.
TEST(PixelFragments, EqualHeightsCompositeInArrivalOrder) {
  const PixelValue v = composite({fragment(1, 0.5f, kRed, 1), fragment(1, 0.5f, kBlue, 1)}, 1);
  EXPECT_FLOAT_EQ(v.color.r, 0.5f);
  EXPECT_FLOAT_EQ(v.color.b, 0.25f);
}

// A mask of more than 64 samples: samples 0..255 of four words.
TEST(PixelFragments, WideMasksCoverAllTheirSamples) {
  PixelFragment<4> f{};
  for (int s = 0; s < 256; s += 2) f.covers.set(s);
  f.z = 1, f.alpha = 1, f.color = kWhite;
  PixelCompositor compositor;
  const std::vector<PixelFragment<4>> fragments{f};
  const PixelValue v = compositor.composite(std::span<const PixelFragment<4>>(fragments), 256);
  EXPECT_FLOAT_EQ(v.alpha, 0.5f);
}

}  // namespace
}  // namespace fur
