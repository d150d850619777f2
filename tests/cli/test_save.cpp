// save_png and save_exr: what they store (read back with load_image,
// load_map and read_exr), and that saves are atomic and refuse bad images.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "image_io.hpp"
#include "io_expectations.hpp"
#include "io_test_images.hpp"

namespace fur::test {
namespace {

namespace fs = std::filesystem;
using cli::Encoding;

using SaveImage = ScratchTest;

TEST_F(SaveImage, PngSrgbRoundTrips8And16Bit) {
  const fur::Image original = pattern(3);
  const fs::path png8 = scratch.file("out8.png");
  const fs::path png16 = scratch.file("out16.png");
  cli::save_png(png8, original, Encoding::srgb);
  cli::save_png(png16, original, Encoding::srgb, 16);
  EXPECT_TRUE(close_8bit(cli::load_image(png8).color, original));
  const cli::LoadedImage loaded16 = cli::load_image(png16);
  EXPECT_TRUE(all_within(loaded16.color, original, 1e-4f));
  EXPECT_EQ(loaded16.description, "37x23 16-bit RGB PNG");
}

// An 8-bit sRGB file holds lround(255 linear_to_srgb(v)) for every v, the
// values just either side of each step between two codes included (save_png
// finds the codes from a table of the steps, not from the curve).
TEST_F(SaveImage, Png8BitSrgbHoldsTheNearestCodeOfEveryValue) {
  std::vector<float> values;
  for (int i = 0; i <= 4096; ++i) values.push_back(i / 4096.0f);
  for (int code = 1; code <= 255; ++code) {
    float v = cli::srgb_to_linear((code - 0.5f) / 255.0f);
    for (int ulp = 0; ulp < 8; ++ulp) v = std::nextafter(v, 0.0f);
    for (int ulp = 0; ulp < 16; ++ulp, v = std::nextafter(v, 1.0f)) values.push_back(v);
  }
  fur::Image grey(static_cast<int>(values.size()), 1, 3);
  for (std::size_t i = 0; i < values.size(); ++i)
    for (int c = 0; c < 3; ++c) grey.pixels[3 * i + c] = values[i];
  const fs::path file = scratch.file("steps.png");
  cli::save_png(file, grey, Encoding::srgb);
  const fur::Image stored = cli::load_map(file);  // grey: the stored code / 255
  int wrong = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const long expected = std::lround(cli::linear_to_srgb(values[i]) * 255.0f);
    wrong += std::lround(stored.pixels[i] * 255.0f) != expected;
  }
  EXPECT_EQ(wrong, 0) << "of " << values.size() << " values";
}

TEST_F(SaveImage, PngKeepsAlphaLinear) {
  const fur::Image original = pattern(4);
  const fs::path file = scratch.file("rgba.png");
  cli::save_png(file, original, Encoding::srgb);
  const cli::LoadedImage loaded = cli::load_image(file);
  ASSERT_FALSE(loaded.alpha.empty());
  EXPECT_NEAR(loaded.alpha.at(36, 5), original.at(36, 5, 3), 0.5f / 255);
  EXPECT_NEAR(loaded.alpha.at(0, 5), original.at(0, 5, 3), 0.5f / 255);
  EXPECT_TRUE(close_8bit(loaded.color, expected_color(original)));
}

TEST_F(SaveImage, PngRawWritesValuesUnencoded) {
  const fur::Image normals = pattern(3);
  const fs::path file = scratch.file("normals.png");
  cli::save_png(file, normals, Encoding::raw);
  // load_image decodes the file as sRGB, so re-encoding gives the stored values.
  fur::Image stored = cli::load_image(file).color;
  for (float& v : stored.pixels) v = cli::linear_to_srgb(v);
  EXPECT_TRUE(all_within(stored, normals, 0.5f / 255 + 1e-5f));
}

// The file holds the nearest step to each value, whatever conversions babl
// would choose on this machine or has kept in its cache from earlier runs
// (some of its float-to-integer conversions truncate).
TEST_F(SaveImage, PngRaw16BitGreyReadsBackAsMap) {
  const fur::Image mask = gradient(1);
  const fs::path file = scratch.file("mask.png");
  cli::save_png(file, mask, Encoding::raw, 16);
  fur::Image nearest = mask;
  for (float& v : nearest.pixels) v = std::round(v * 65535) / 65535;
  EXPECT_TRUE(all_within(cli::load_map(file), nearest, 1e-7f));
}

TEST_F(SaveImage, PngRawStoresTheNearestStepAtEveryDepth) {
  for (int bits : {8, 16}) {
    const float steps = bits == 8 ? 255.0f : 65535.0f;
    const fur::Image normals = gradient(3);
    fur::Image nearest = normals;
    for (float& v : nearest.pixels) v = std::round(v * steps) / steps;
    const fs::path file = scratch.file("normals" + std::to_string(bits) + ".png");
    cli::save_png(file, normals, Encoding::raw, bits);
    EXPECT_TRUE(all_within(cli::load_direction_map(file), nearest, 1e-7f)) << bits << "-bit";
  }
  // By hand: 100.6 steps of 255 are stored as 101, 0.4 of a step as 0.
  fur::Image two(2, 1, 1);
  two.pixels = {100.6f / 255, 0.4f / 255};
  const fs::path file = scratch.file("two.png");
  cli::save_png(file, two, Encoding::raw);
  const fur::Image map = cli::load_map(file);
  EXPECT_NEAR(map.at(0, 0), 101.0f / 255, 1e-7f);
  EXPECT_EQ(map.at(1, 0), 0.0f);
}

TEST_F(SaveImage, PngClampsOutOfRangeValues) {
  fur::Image image(4, 1, 1);
  image.pixels = {-1.0f, 2.0f, std::numeric_limits<float>::quiet_NaN(),
                  std::numeric_limits<float>::infinity()};
  const fs::path file = scratch.file("clamped.png");
  cli::save_png(file, image, Encoding::srgb);
  const fur::Image map = cli::load_map(file);
  EXPECT_EQ(map.at(0, 0), 0.0f);
  EXPECT_EQ(map.at(1, 0), 1.0f);
  EXPECT_EQ(map.at(2, 0), 0.0f);
  EXPECT_EQ(map.at(3, 0), 1.0f);
}

TEST_F(SaveImage, ExrRoundTripsExactly) {
  for (int channels : {1, 3, 4}) {
    fur::Image original = pattern(channels);
    original.at(3, 4, 0) = -2.5f;
    original.at(4, 4, 0) = 1e6f;
    const fs::path file = scratch.file("out" + std::to_string(channels) + ".exr");
    cli::save_exr(file, original);
    EXPECT_TRUE(identical(cli::read_exr(file), original)) << channels << " channels";
  }
}

TEST_F(SaveImage, SavedExrLoadsThroughGegl) {
  const fur::Image original = hdr_pattern(true);
  const fs::path file = scratch.file("hdr.exr");
  cli::save_exr(file, original);
  const cli::LoadedImage loaded = cli::load_image(file);
  EXPECT_TRUE(loaded.floating_point);
  EXPECT_TRUE(identical(loaded.color, original));
}

TEST_F(SaveImage, IntoMissingFolderThrowsAndLeavesNoFile) {
  const fs::path folder = scratch.file("missing");
  const fs::path png = folder / "out.png";
  const fs::path exr = folder / "out.exr";
  EXPECT_ERROR_NAMING(cli::save_png(png, pattern(3), Encoding::srgb), png);
  EXPECT_ERROR_NAMING(cli::save_exr(exr, pattern(3)), exr);
  EXPECT_FALSE(fs::exists(folder));
  EXPECT_TRUE(names_in(scratch.path()).empty());
}

TEST_F(SaveImage, FailedRenameLeavesNoTemporaryFile) {
  // The target is a folder: the temporary file is written, the rename fails.
  const fs::path png = scratch.file("taken.png");
  const fs::path exr = scratch.file("taken.exr");
  fs::create_directory(png);
  fs::create_directory(exr);
  EXPECT_ERROR_NAMING(cli::save_png(png, pattern(3), Encoding::srgb), png);
  EXPECT_ERROR_NAMING(cli::save_exr(exr, pattern(3)), exr);
  EXPECT_EQ(names_in(scratch.path()), (std::set<std::string>{"taken.exr", "taken.png"}));
  EXPECT_TRUE(fs::is_directory(png));
}

TEST_F(SaveImage, InvalidImagesAreRefusedNamingTheFile) {
  const fs::path png = scratch.file("bad.png");
  const fs::path exr = scratch.file("bad.exr");
  EXPECT_ERROR_NAMING(cli::save_png(png, fur::Image(), Encoding::srgb), png);
  EXPECT_ERROR_NAMING(cli::save_png(png, fur::Image(2, 2, 2), Encoding::srgb), png);
  EXPECT_ERROR_NAMING(cli::save_png(png, pattern(3), Encoding::srgb, 12), png);
  EXPECT_ERROR_NAMING(cli::save_exr(exr, fur::Image(2, 2, 5)), exr);
  EXPECT_TRUE(names_in(scratch.path()).empty());
}

TEST_F(SaveImage, SavesLeaveOnlyTheirFilesAndReplaceOldOnes) {
  const fs::path png = scratch.file("result.png");
  const fs::path exr = scratch.file("result.exr");
  cli::save_png(png, solid(2, 2, {0.0f, 0.0f, 0.0f}), Encoding::srgb);
  cli::save_png(png, solid(3, 2, {1.0f, 1.0f, 1.0f}), Encoding::srgb, 16);
  cli::save_exr(exr, solid(2, 2, {0.5f}));
  cli::save_exr(exr, solid(5, 1, {0.25f}));
  EXPECT_EQ(names_in(scratch.path()), (std::set<std::string>{"result.exr", "result.png"}));
  EXPECT_EQ(cli::load_image(png).color.width, 3);
  const fur::Image reread = cli::read_exr(exr);
  EXPECT_EQ(reread.width, 5);
  EXPECT_EQ(reread.at(4, 0), 0.25f);
  // Saved files get the permissions of any new file, not the temporary file's private ones.
  const fs::path plain = scratch.file("plain.txt");
  write_text(plain, "x");
  EXPECT_EQ(fs::status(png).permissions(), fs::status(plain).permissions());
  EXPECT_EQ(fs::status(exr).permissions(), fs::status(plain).permissions());
}

}  // namespace
}  // namespace fur::test
