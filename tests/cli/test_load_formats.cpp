// load_image, load_map and load_color_map on every format they read, in
// files written by GEGL's own savers (see sample_files.hpp): the values, the
// description, alpha, and how maps and non-finite pixels are treated.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "image_io.hpp"
#include "io_expectations.hpp"
#include "io_test_images.hpp"
#include "sample_files.hpp"

namespace fur::test {
namespace {

namespace fs = std::filesystem;
using cli::srgb_to_linear;

// ---------------------------------------------------------------------------
// Every format

class EveryFormat : public ::testing::TestWithParam<SampleFormat> {
 protected:
  // The format's test image, written as `name` + its extension.
  fs::path write(const std::string& name) const {
    const fs::path file = scratch.file(name + sample_extension(GetParam()));
    write_sample(file, image_for(GetParam()), GetParam());
    return file;
  }

  ScratchDir scratch;
};

TEST_P(EveryFormat, LoadImageReturnsTheLinearValues) {
  const SampleFormat format = GetParam();
  const fur::Image original = image_for(format);
  const cli::LoadedImage loaded = cli::load_image(write("sample"));

  EXPECT_TRUE(close_for_format(format, loaded.color, expected_color(original)));
  EXPECT_EQ(loaded.floating_point, sample_is_floating_point(format));
  EXPECT_EQ(loaded.nonfinite_pixels, 0u);
  EXPECT_NE(loaded.description.find("37x23"), std::string::npos) << loaded.description;
  if (sample_channels(format) == 4) {
    ASSERT_FALSE(loaded.alpha.empty());
    fur::Image expected_alpha(test_width, test_height, 1);
    for (std::size_t i = 0; i < expected_alpha.pixels.size(); ++i)
      expected_alpha.pixels[i] = original.pixels[i * 4 + 3];
    EXPECT_TRUE(all_within(loaded.alpha, expected_alpha, 0.5f / 255 + 1e-6f));
  } else {
    EXPECT_TRUE(loaded.alpha.empty());
  }
}

TEST_P(EveryFormat, LoadColorMapIsTheLinearColour) {
  const fur::Image original = image_for(GetParam());
  EXPECT_TRUE(close_for_format(GetParam(), cli::load_color_map(write("sample")),
                               expected_color(original)));
}

// The loader is chosen by the file's first bytes; the name only has to agree.
TEST_P(EveryFormat, IsRecognisedByContentAlone) {
  const fs::path named = write("sample");
  const fs::path bare = scratch.file("sample");
  fs::copy_file(named, bare);
  EXPECT_EQ(cli::load_image(bare).description, cli::load_image(named).description);
}

TEST_P(EveryFormat, TruncatedFileIsRefused) {
  const fs::path truncated = scratch.file("truncated" + sample_extension(GetParam()));
  write_truncated_copy(write("whole"), truncated, 0.5);
  EXPECT_ERROR_NAMING(cli::load_image(truncated), truncated);
  EXPECT_ERROR_NAMING(cli::load_map(truncated), truncated);
}

INSTANTIATE_TEST_SUITE_P(Formats, EveryFormat, ::testing::ValuesIn(all_sample_formats()),
                         [](const auto& info) { return sample_format_name(info.param); });

// ---------------------------------------------------------------------------
// Specific values

using LoadImage = ScratchTest;

TEST_F(LoadImage, Png16ValueHalfwayIsSrgbDecoded) {
  const fs::path file = scratch.file("half.png");
  write_sample(file, solid(4, 3, {32768.0f / 65535, 32768.0f / 65535, 32768.0f / 65535}),
               SampleFormat::png16, SampleValues::stored);
  const cli::LoadedImage loaded = cli::load_image(file);
  EXPECT_NEAR(loaded.color.at(1, 1, 0), 0.214f, 1e-3f);
  EXPECT_NEAR(loaded.color.at(1, 1, 2), srgb_to_linear(32768.0f / 65535), 1e-6f);
  EXPECT_FALSE(loaded.floating_point);
  EXPECT_EQ(loaded.description, "4x3 16-bit RGB PNG");
}

TEST_F(LoadImage, GreyFileGivesThreeEqualChannels) {
  const fs::path file = scratch.file("grey.pgm");
  write_sample(file, solid(3, 2, {0.5f}), SampleFormat::pgm);
  const cli::LoadedImage loaded = cli::load_image(file);
  ASSERT_EQ(loaded.color.channels, 3);
  EXPECT_NEAR(loaded.color.at(2, 1, 0), 0.5f, 0.005f);
  EXPECT_EQ(loaded.color.at(2, 1, 0), loaded.color.at(2, 1, 1));
  EXPECT_EQ(loaded.color.at(2, 1, 0), loaded.color.at(2, 1, 2));
}

TEST_F(LoadImage, NonFiniteFloatPixelsAreReplacedAndCounted) {
  const fs::path file = scratch.file("broken.exr");
  const float inf = std::numeric_limits<float>::infinity();
  fur::Image image = solid(4, 3, {0.5f, 0.25f, 2.0f});
  image.at(3, 2, 0) = 7.0f;  // the red channel's largest finite value
  image.at(1, 1, 0) = std::numeric_limits<float>::quiet_NaN();
  image.at(2, 1, 0) = inf;
  image.at(0, 2, 2) = -inf;
  image.at(1, 2, 1) = -0.5f;  // negative but finite: kept
  write_sample(file, image, SampleFormat::exr_float);

  const cli::LoadedImage loaded = cli::load_image(file);
  EXPECT_EQ(loaded.nonfinite_pixels, 3u);
  EXPECT_EQ(loaded.color.at(1, 1, 0), 0.0f);
  EXPECT_EQ(loaded.color.at(2, 1, 0), 7.0f);
  EXPECT_EQ(loaded.color.at(0, 2, 2), 0.0f);
  EXPECT_EQ(loaded.color.at(1, 2, 1), -0.5f);
  EXPECT_EQ(loaded.color.at(0, 0, 1), 0.25f);
}

// An OpenEXR photo of plain float channels is read by OpenEXR itself: the
// values exactly as stored, beyond [0, 1] and negative too, alpha apart.
TEST_F(LoadImage, PlainOpenExrGivesItsValuesExactly) {
  const fs::path file = scratch.file("plain.exr");
  fur::Image image(5, 4, 4);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = 0.37f * static_cast<float>(i) - 3.0f;
  cli::save_exr(file, image);
  const cli::LoadedImage loaded = cli::load_image(file);
  EXPECT_EQ(loaded.description, "5x4 32-bit float RGBA OpenEXR");
  ASSERT_EQ(loaded.alpha.pixel_count(), image.pixel_count());
  for (std::size_t i = 0; i < image.pixel_count(); ++i) {
    for (int c = 0; c < 3; ++c) EXPECT_EQ(loaded.color.pixels[3 * i + c], image.pixels[4 * i + c]);
    EXPECT_EQ(loaded.alpha.pixels[i], image.pixels[4 * i + 3]);
  }
  fur::Image grey(3, 2, 1);
  grey.pixels = {0.5f, 2.0f, 0.0f, 9.0f, 0.125f, 1.0f};
  cli::save_exr(file, grey);
  const cli::LoadedImage loaded_grey = cli::load_image(file);
  EXPECT_EQ(loaded_grey.description, "3x2 32-bit float grey OpenEXR");
  EXPECT_TRUE(loaded_grey.alpha.empty());
  for (std::size_t i = 0; i < grey.pixel_count(); ++i)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(loaded_grey.color.pixels[3 * i + c], grey.pixels[i]);
}

// Luminance and chroma channels (Y, RY, BY) become colour, not just the grey
// of Y, and without GEGL's exr-load (it corrupted memory on such a file).
TEST_F(LoadImage, LuminanceChromaOpenExrKeepsItsColour) {
  const fs::path file = scratch.file("chroma.exr");
  write_luminance_chroma_exr(file, solid(8, 6, {0.8f, 0.3f, 0.1f}));
  const cli::LoadedImage loaded = cli::load_image(file);
  EXPECT_NEAR(loaded.color.at(3, 3, 0), 0.8f, 0.05f);
  EXPECT_NEAR(loaded.color.at(3, 3, 1), 0.3f, 0.05f);
  EXPECT_NEAR(loaded.color.at(3, 3, 2), 0.1f, 0.05f);
}

// Palette images (with transparency) and grey of under 8 bits, interlaced or
// not: libpng expands them to the samples they stand for.
TEST_F(LoadImage, PalettePngGivesItsColoursAndTransparency) {
  const fs::path file = scratch.file("palette.png");
  RawPng raw{.width = 3, .height = 2, .palette_image = true};
  raw.palette = {255, 0, 0, 0, 128, 0, 20, 40, 255};
  raw.alpha = {255, 0, 51};
  raw.rows = {{0, 1, 2}, {2, 1, 0}};
  write_raw_png(file, raw);
  const cli::LoadedImage loaded = cli::load_image(file);
  EXPECT_EQ(loaded.description, "3x2 8-bit RGBA PNG");
  EXPECT_EQ(loaded.color.at(0, 0, 0), 1.0f);
  EXPECT_EQ(loaded.color.at(1, 0, 1), cli::srgb_to_linear(128 / 255.0f));
  EXPECT_EQ(loaded.color.at(2, 0, 2), 1.0f);
  ASSERT_FALSE(loaded.alpha.empty());
  EXPECT_EQ(loaded.alpha.at(0, 0), 1.0f);
  EXPECT_EQ(loaded.alpha.at(1, 1), 0.0f);
  EXPECT_NEAR(loaded.alpha.at(0, 1), 0.2f, 1e-6f);
}

TEST_F(LoadImage, OneBitInterlacedGreyPngGivesBlackAndWhite) {
  const fs::path file = scratch.file("bits.png");
  RawPng raw{.width = 10, .height = 9, .bits = 1, .interlaced = true};
  for (int y = 0; y < raw.height; ++y) raw.rows.push_back({static_cast<unsigned char>(y % 2 ? 0xAA : 0x55), 0xC0});
  write_raw_png(file, raw);
  const fur::Image map = cli::load_map(file);
  ASSERT_EQ(map.width, 10);
  for (int y = 0; y < 9; ++y)
    for (int x = 0; x < 10; ++x) {
      const int bit = x < 8 ? ((y % 2 ? 0xAA : 0x55) >> (7 - x)) & 1 : ((0xC0 >> (15 - x)) & 1);
      EXPECT_EQ(map.at(x, y), static_cast<float>(bit)) << x << ", " << y;
    }
}

TEST_F(LoadImage, DescriptionNamesSizeDepthAndFormat) {
  const fs::path png = scratch.file("a.png");
  const fs::path exr = scratch.file("b.exr");
  write_sample(png, pattern(4), SampleFormat::png8_rgba);
  write_sample(exr, pattern(3), SampleFormat::exr_half);
  EXPECT_EQ(cli::load_image(png).description, "37x23 8-bit RGBA PNG");
  EXPECT_NE(cli::load_image(exr).description.find("OpenEXR"), std::string::npos);
}

// Names that are no known extension, or one in capitals, do not matter.
TEST_F(LoadImage, FileIsRecognisedByContentWhateverItsExtension) {
  const fs::path png = scratch.file("photo.png");
  write_sample(png, pattern(3), SampleFormat::png8);
  for (const char* name : {"photo", "photo.dat", "PHOTO.PNG"}) {
    fs::copy_file(png, scratch.file(name));
    EXPECT_TRUE(close_8bit(cli::load_image(scratch.file(name)).color, pattern(3))) << name;
  }
}

TEST_F(LoadImage, SixteenBitPgmIsScaledBy65535) {
  const fs::path file = scratch.file("deep.pgm");
  write_text(file, std::string("P5\n2 1\n65535\n") + std::string{'\x80', '\x00', '\xff', '\xff'});
  const cli::LoadedImage loaded = cli::load_image(file);
  EXPECT_NE(loaded.description.find("16-bit"), std::string::npos) << loaded.description;
  const fur::Image map = cli::load_map(file);
  EXPECT_NEAR(map.at(0, 0), 32768.0f / 65535, 1e-6f);
  EXPECT_NEAR(map.at(1, 0), 1.0f, 1e-6f);
}

TEST_F(LoadImage, NestedSessionsAreHarmless) {
  {
    cli::GeglSession inner;  // the test environment's session stays the outer one
  }
  const fs::path file = scratch.file("after.pgm");
  write_sample(file, solid(2, 2, {0.5f}), SampleFormat::pgm);
  EXPECT_EQ(cli::load_image(file).color.width, 2);
}

// ---------------------------------------------------------------------------
// Radiance HDR as other programs write it: run-length encoded scanlines

// 40x3: a flat sky on the left (runs), a ramp on the right (literals), a sun.
constexpr int sky_width = 40, sky_height = 3;
std::vector<Rgbe> sky_pixels() {
  std::vector<Rgbe> pixels;
  for (int y = 0; y < sky_height; ++y)
    for (int x = 0; x < sky_width; ++x)
      pixels.push_back(x < 20 ? Rgbe{128, 160, 255, 127}
                              : Rgbe{static_cast<unsigned char>(6 * x),
                                     static_cast<unsigned char>(100 + y), 40,
                                     static_cast<unsigned char>(130 + y)});
  pixels[1 * sky_width + 33] = {255, 240, 200, 140};
  return pixels;
}

fur::Image sky_linear() {
  const std::vector<Rgbe> pixels = sky_pixels();
  fur::Image image(sky_width, sky_height, 3);
  for (std::size_t i = 0; i < pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) image.pixels[3 * i + c] = rgbe_value(pixels[i], c);
  return image;
}

using LoadRadiance = ScratchTest;

TEST_F(LoadRadiance, RunLengthEncodedScanlinesGiveTheirPixels) {
  const fs::path file = scratch.file("sky.hdr");
  write_text(file, radiance_rle(sky_width, sky_height, sky_pixels()));
  const cli::LoadedImage loaded = cli::load_image(file);
  EXPECT_EQ(loaded.description, "40x3 32-bit float RGB Radiance HDR");
  EXPECT_TRUE(loaded.floating_point);
  EXPECT_TRUE(loaded.alpha.empty());
  EXPECT_TRUE(identical(loaded.color, sky_linear()));
  // By hand: 128 * 2^(127 - 136) = 0.25; the sun 255 * 2^(140 - 136) = 4080.
  EXPECT_EQ(loaded.color.at(0, 0, 0), 0.25f);
  EXPECT_EQ(loaded.color.at(33, 1, 0), 4080.0f);
}

TEST_F(LoadRadiance, BottomUpScanlinesAreTurnedUpright) {
  const fs::path file = scratch.file("sky_up.hdr");
  write_text(file, radiance_rle(sky_width, sky_height, sky_pixels(), true));
  EXPECT_TRUE(identical(cli::load_image(file).color, sky_linear()));
}

TEST_F(LoadRadiance, ColumnScanlinesAreReadDownEachColumn) {
  // "+X 2 -Y 2": the first scanline is the left column, read from the top.
  const fs::path file = scratch.file("columns.hdr");
  const std::string pixels("\x80\x00\x00\x81" "\x00\x80\x00\x81"   // (0,0) red, (0,1) green
                           "\x00\x00\x80\x81" "\x80\x80\x80\x81",  // (1,0) blue, (1,1) white
                           16);
  write_text(file, "#?RADIANCE\n\n+X 2 -Y 2\n" + pixels);
  const fur::Image color = cli::load_image(file).color;
  ASSERT_EQ(color.width, 2);
  ASSERT_EQ(color.height, 2);
  EXPECT_EQ(color.at(0, 0, 0), 1.0f);
  EXPECT_EQ(color.at(0, 1, 1), 1.0f);
  EXPECT_EQ(color.at(1, 0, 2), 1.0f);
  EXPECT_EQ(color.at(1, 0, 0), 0.0f);
  EXPECT_EQ(color.at(1, 1, 0), 1.0f);
}

TEST_F(LoadRadiance, DamagedRunLengthScanlinesAreRefused) {
  const std::string whole = radiance_rle(sky_width, sky_height, sky_pixels());
  const fs::path cut = scratch.file("cut.hdr");
  write_text(cut, whole.substr(0, whole.size() - 5));
  EXPECT_ERROR_MENTIONING(cli::load_image(cut), cut.string(), "truncated");
  // The first scanline's first code, a run of 20 sky values, made 127 long:
  // longer than the 40-pixel scanline.
  std::string overrun = whole;
  const std::size_t first_code = whole.find("+X 40\n") + 6 + 4;
  ASSERT_EQ(static_cast<unsigned char>(overrun[first_code]), 128 + 20);
  overrun[first_code] = static_cast<char>(128 + 127);
  const fs::path bad = scratch.file("overrun.hdr");
  write_text(bad, overrun);
  EXPECT_ERROR_NAMING(cli::load_image(bad), bad);
}

TEST_F(LoadRadiance, OldStyleRepeatsCopyThePixelBefore) {
  // One 8-pixel scanline: (128, 64, 32) at exponent 129, then "repeat 7 times".
  const fs::path file = scratch.file("old.hdr");
  write_text(file, std::string("#?RADIANCE\n\n-Y 1 +X 8\n") + "\x80\x40\x20\x81" +
                       "\x01\x01\x01\x07");
  const fur::Image color = cli::load_image(file).color;
  ASSERT_EQ(color.width, 8);
  EXPECT_TRUE(identical(color, solid(8, 1, {1.0f, 0.5f, 0.25f})));
  // A repeat with nothing before it is damage, not a pixel.
  const fs::path bad = scratch.file("old_bad.hdr");
  write_text(bad, std::string("#?RADIANCE\n\n-Y 1 +X 8\n") + "\x01\x01\x01\x08");
  EXPECT_ERROR_NAMING(cli::load_image(bad), bad);
}

// ---------------------------------------------------------------------------
// Maps: stored values, not linearised

using LoadMap = ScratchTest;

TEST_F(LoadMap, Keeps8BitGreyValuesAsStored) {
  const fs::path file = scratch.file("mask.pgm");
  write_sample(file, solid(5, 4, {128.0f / 255}), SampleFormat::pgm, SampleValues::stored);
  const fur::Image map = cli::load_map(file);
  ASSERT_EQ(map.channels, 1);
  ASSERT_EQ(map.width, 5);
  ASSERT_EQ(map.height, 4);
  EXPECT_NEAR(map.at(3, 2), 128.0f / 255, 1e-6f);
  // load_image, by contrast, linearises the same file.
  EXPECT_NEAR(cli::load_image(file).color.at(3, 2), srgb_to_linear(128.0f / 255), 1e-6f);
}

TEST_F(LoadMap, Scales16BitGrey) {
  const fs::path file = scratch.file("density.png");
  write_sample(file, solid(2, 2, {0.25f}), SampleFormat::png16_gray, SampleValues::stored);
  EXPECT_NEAR(cli::load_map(file).at(1, 1), 0.25f, 1.0f / 65535);
}

TEST_F(LoadMap, ReducesRgbByRec709Weights) {
  const fs::path file = scratch.file("map.ppm");
  fur::Image rgb = solid(3, 1, {0, 0, 0});
  set_pixel(rgb, 0, 0, {1, 0, 0});
  set_pixel(rgb, 1, 0, {0, 1, 0});
  set_pixel(rgb, 2, 0, {0, 0, 1});
  write_sample(file, rgb, SampleFormat::ppm, SampleValues::stored);
  const fur::Image map = cli::load_map(file);
  EXPECT_NEAR(map.at(0, 0), 0.2126f, 1e-6f);
  EXPECT_NEAR(map.at(1, 0), 0.7152f, 1e-6f);
  EXPECT_NEAR(map.at(2, 0), 0.0722f, 1e-6f);
}

TEST_F(LoadMap, TakesFloatAsIsAndClamps) {
  const fs::path file = scratch.file("length.exr");
  const float nan = std::numeric_limits<float>::quiet_NaN();
  fur::Image grey(4, 1, 1);
  grey.pixels = {0.3f, 2.0f, -1.0f, nan};
  cli::save_exr(file, grey);
  const fur::Image map = cli::load_map(file);
  ASSERT_EQ(map.width, 4);
  EXPECT_FLOAT_EQ(map.at(0, 0), 0.3f);
  EXPECT_EQ(map.at(1, 0), 1.0f);
  EXPECT_EQ(map.at(2, 0), 0.0f);
  EXPECT_EQ(map.at(3, 0), 0.0f);
}

TEST_F(LoadMap, AsciiPgmIsReadAndCheckedForMissingValues) {
  const fs::path whole = scratch.file("ascii.pgm");
  const fs::path cut = scratch.file("ascii_cut.pgm");
  write_text(whole, "P2\n# a comment\n2 2\n255\n0 128\n255 64\n");
  write_text(cut, "P2\n2 2\n255\n0 128\n255\n");
  const fur::Image map = cli::load_map(whole);
  EXPECT_NEAR(map.at(1, 0), 128.0f / 255, 1e-6f);
  EXPECT_NEAR(map.at(1, 1), 64.0f / 255, 1e-6f);
  EXPECT_ERROR_NAMING(cli::load_map(cut), cut);
}

}  // namespace
}  // namespace fur::test
