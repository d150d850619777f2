// downsample_inputs: the preview's inputs shrunk by area averaging.

#include <gtest/gtest.h>

#include <numeric>

#include "fur/error.hpp"
#include "fur/preview_session.hpp"

namespace fur {
namespace {

// A one-channel image holding `values` row by row.
Image grey(int width, int height, std::initializer_list<float> values) {
  Image image(width, height, 1);
  std::copy(values.begin(), values.end(), image.pixels.begin());
  return image;
}

PreviewInputs photo_only(const Image& photo) {
  PreviewInputs inputs;
  inputs.photo = photo;
  inputs.mask = Image(photo.width, photo.height, 1, 1.0f);
  return inputs;
}

TEST(Downsample, HalvesByMeansOfTwoByTwoBlocks) {
  PreviewInputs inputs = photo_only(Image(4, 4, 3));
  inputs.mask = grey(4, 4, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15});
  const PreviewInputs small = downsample_inputs(inputs, 2, 2);
  ASSERT_EQ(small.mask.width, 2);
  ASSERT_EQ(small.mask.height, 2);
  EXPECT_FLOAT_EQ(small.mask.at(0, 0), (0 + 1 + 4 + 5) / 4.0f);
  EXPECT_FLOAT_EQ(small.mask.at(1, 0), (2 + 3 + 6 + 7) / 4.0f);
  EXPECT_FLOAT_EQ(small.mask.at(0, 1), (8 + 9 + 12 + 13) / 4.0f);
  EXPECT_FLOAT_EQ(small.mask.at(1, 1), (10 + 11 + 14 + 15) / 4.0f);
}

TEST(Downsample, WeighsPixelsCutByAnEdgeByTheirPartInside) {
  // Three pixels into two: each output pixel covers one and a half inputs.
  PreviewInputs inputs = photo_only(Image(3, 1, 3));
  inputs.mask = grey(3, 1, {0.0f, 3.0f, 6.0f});
  const PreviewInputs small = downsample_inputs(inputs, 2, 1);
  EXPECT_FLOAT_EQ(small.mask.at(0, 0), (1.0f * 0.0f + 0.5f * 3.0f) / 1.5f);
  EXPECT_FLOAT_EQ(small.mask.at(1, 0), (0.5f * 3.0f + 1.0f * 6.0f) / 1.5f);
}

TEST(Downsample, FiltersEveryChannelOnItsOwn) {
  Image photo(2, 1, 3);
  const float left[] = {0.1f, 0.5f, 0.9f}, right[] = {0.3f, 0.0f, 0.2f};
  for (int c = 0; c < 3; ++c) photo.at(0, 0, c) = left[c], photo.at(1, 0, c) = right[c];
  const PreviewInputs small = downsample_inputs(photo_only(photo), 1, 1);
  for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(small.photo.at(0, 0, c), 0.5f * (left[c] + right[c]));
}

TEST(Downsample, KeepsAConstantImageConstant) {
  const PreviewInputs small = downsample_inputs(photo_only(Image(7, 5, 3, 0.37f)), 3, 2);
  ASSERT_EQ(small.photo.pixels.size(), 3u * 2u * 3u);
  for (float v : small.photo.pixels) EXPECT_EQ(v, 0.37f);
}

TEST(Downsample, KeepsTheMeanAtAnyRatio) {
  // Every output pixel covers the same area, so the means agree.
  Image photo(10, 7, 3);
  for (std::size_t i = 0; i < photo.pixels.size(); ++i) photo.pixels[i] = float((i * 37) % 101) / 100.0f;
  const PreviewInputs small = downsample_inputs(photo_only(photo), 3, 4);
  const auto mean = [](const Image& image) {
    return std::accumulate(image.pixels.begin(), image.pixels.end(), 0.0) / image.pixels.size();
  };
  EXPECT_NEAR(mean(small.photo), mean(photo), 1e-6);
}

TEST(Downsample, TheInputsOwnSizeCopiesThem) {
  Image photo(5, 3, 3);
  for (std::size_t i = 0; i < photo.pixels.size(); ++i) photo.pixels[i] = float(i) / 7.0f;
  EXPECT_EQ(downsample_inputs(photo_only(photo), 5, 3).photo.pixels, photo.pixels);
}

TEST(Downsample, EveryInputShrinksAndEmptyOnesStayEmpty) {
  PreviewInputs inputs = photo_only(Image(8, 6, 3, 0.5f));
  inputs.alpha = Image(8, 6, 1, 1.0f);
  inputs.maps.direction = Image(8, 6, 3, 0.5f);
  const PreviewInputs small = downsample_inputs(inputs, 4, 3);
  for (const Image* image : {&small.photo, &small.alpha, &small.mask, &small.maps.direction}) {
    EXPECT_EQ(image->width, 4);
    EXPECT_EQ(image->height, 3);
  }
  EXPECT_EQ(small.photo.channels, 3);
  EXPECT_EQ(small.alpha.channels, 1);
  EXPECT_EQ(small.maps.direction.channels, 3);
  EXPECT_TRUE(small.maps.density.empty());
  EXPECT_TRUE(small.maps.length.empty());
  EXPECT_TRUE(small.color.empty());
}

TEST(Downsample, RefusesInputsOfDifferentSizes) {
  PreviewInputs inputs = photo_only(Image(8, 6, 3));
  inputs.maps.length = Image(8, 5, 1);
  EXPECT_THROW(downsample_inputs(inputs, 4, 3), Error);
  inputs = photo_only(Image(8, 6, 3));
  inputs.mask = Image(6, 8, 1);
  EXPECT_THROW(downsample_inputs(inputs, 4, 3), Error);
}

TEST(Downsample, RefusesSizesBelowOneOrAboveTheInputs) {
  const PreviewInputs inputs = photo_only(Image(8, 6, 3));
  EXPECT_THROW(downsample_inputs(inputs, 0, 3), Error);
  EXPECT_THROW(downsample_inputs(inputs, 4, -1), Error);
  EXPECT_THROW(downsample_inputs(inputs, 9, 3), Error);
  EXPECT_THROW(downsample_inputs(inputs, 4, 7), Error);
  EXPECT_NO_THROW(downsample_inputs(inputs, 1, 1));
}

}  // namespace
}  // namespace fur
