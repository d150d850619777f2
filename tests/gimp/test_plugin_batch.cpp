// plug-in-fur in gimp-console batch mode: for each kind of image, the fur
// arrives as a new layer above the source, and nothing else changes.

#include <gtest/gtest.h>

#include <algorithm>

#include "fur/luminance.hpp"
#include "fur_scenario.hpp"
#include "new_layer_expectations.hpp"
#include "synthetic_scenes.hpp"

namespace fur::test {
namespace {

constexpr int kSize = 192;
const Ellipse kSelection{36, 46, 120, 100};

Scene sphere_scene() { return render_diffuse(Shape::sphere, kSize, {-1, -0.5f, 0.6f}, 0.1f); }

Image grey_of(const Image& rgb) {
  Image grey(rgb.width, rgb.height, 1);
  for (std::size_t i = 0; i < grey.pixel_count(); ++i)
    grey.pixels[i] = fur::rec709_luminance(rgb.pixels[3 * i], rgb.pixels[3 * i + 1], rgb.pixels[3 * i + 2]);
  return grey;
}

// The photo as `format` in `dir`.
std::filesystem::path sphere_photo(const ScratchDir& dir, SampleFormat format) {
  const Scene scene = sphere_scene();
  const auto file = dir.file("photo" + sample_extension(format));
  write_sample(file, sample_channels(format) == 1 ? grey_of(scene.rgb) : scene.rgb, format);
  return file;
}

// Fraction of the pixels inside `region` (shrunk by `inset`) where the fur has some alpha.
double fur_cover(const ExportedLayer& fur, const Ellipse& region, double inset, int min_x = 0) {
  int inside = 0, covered = 0;
  for (int y = 0; y < fur.height; ++y)
    for (int x = min_x; x < fur.width; ++x) {
      if (!region.contains(x, y, -inset)) continue;
      ++inside;
      covered += fur.alpha(x, y) > 0.02f;
    }
  return inside ? double(covered) / inside : 0.0;
}

// The number of pixels with fur where `where_no_fur` says there must be none.
template <typename Predicate>
int fur_pixels_where(const ExportedLayer& fur, Predicate where_no_fur) {
  int count = 0;
  for (int y = 0; y < fur.height; ++y)
    for (int x = 0; x < fur.width; ++x) count += where_no_fur(x, y) && fur.alpha(x, y) != 0.0f;
  return count;
}

// What every successful run shows: the new layer "Fur" on top, right above
// the source, the image's size and precision, with alpha, stored as the source
// is; the source's pixels untouched; the image saved.
void expect_fur_layer_added(const FurScenarioResult& r, int width, int height, int channels_before = 0) {
  expect_new_layer_on_top(r, "Fur", width, height, channels_before);
  if (::testing::Test::HasFatalFailure()) return;
  EXPECT_TRUE(r.fur.has_alpha);
  EXPECT_EQ(r.after.type, r.before.type);
  EXPECT_TRUE(r.after.values == r.before.values) << "the source layer changed";
  EXPECT_GT(std::filesystem::file_size(r.saved), 0u);
}

// Fur inside the selection, none farther from it than a strand reaches.
void expect_fur_on_selection(const FurScenarioResult& r, const Ellipse& selection) {
  const double reach = strand_reach(std::min(r.fur.width, r.fur.height));
  EXPECT_GT(fur_cover(r.fur, selection, reach), 0.5);
  EXPECT_EQ(fur_pixels_where(r.fur, [&](int x, int y) { return !selection.contains(x, y, reach); }), 0);
}

struct FormatCase {
  SampleFormat format;
  const char* stored_type;  // of the source and so of the fur layer
  int fur_channels;         // 4 for RGBA, 2 for grey with alpha
};

// 8-bit, 16-bit and 32-bit float RGB, and 8-bit grey.
class PluginOnFormat : public ::testing::TestWithParam<FormatCase> {};

TEST_P(PluginOnFormat, AddsFurAboveTheSourceInTheImagePrecision) {
  ScratchDir dir;
  FurScenario scenario{.photo = sphere_photo(dir, GetParam().format), .selection = kSelection};
  const FurScenarioResult r = run_fur_scenario(scenario, dir);
  expect_fur_layer_added(r, kSize, kSize);
  EXPECT_EQ(r.fur.type, GetParam().stored_type);
  EXPECT_EQ(r.fur.channels, GetParam().fur_channels);
  expect_fur_on_selection(r, kSelection);
}

INSTANTIATE_TEST_SUITE_P(Precisions, PluginOnFormat,
                         ::testing::Values(FormatCase{SampleFormat::png8, "u8", 4},
                                           FormatCase{SampleFormat::png16, "u16", 4},
                                           FormatCase{SampleFormat::tiff_float, "float", 4},
                                           FormatCase{SampleFormat::pgm, "u8", 2}),
                         [](const auto& info) { return sample_format_name(info.param.format); });

// Half floats are a layout the plug-in leaves to babl to convert.
TEST(Plugin, HalfFloatImage) {
  ScratchDir dir;
  FurScenario scenario{.photo = sphere_photo(dir, SampleFormat::png16),
                       .prepare = "(gimp-image-convert-precision image PRECISION-HALF-LINEAR)",
                       .selection = kSelection};
  const FurScenarioResult r = run_fur_scenario(scenario, dir);
  expect_fur_layer_added(r, kSize, kSize);
  EXPECT_EQ(r.fur.type, "half");
  expect_fur_on_selection(r, kSelection);
}

// The canvas is larger than the layer, and the selection reaches past the
// layer's left edge: no fur grows where there is no photo.
TEST(Plugin, LayerWithAnOffsetAndASelectionPastIt) {
  ScratchDir dir;
  constexpr int kCanvas = 256, kLeft = 48, kTop = 40;
  const Ellipse selection{10, 70, 150, 120};
  FurScenario scenario{.photo = sphere_photo(dir, SampleFormat::png8),
                       .prepare = "(gimp-image-resize image 256 256 48 40)",
                       .selection = selection};
  const FurScenarioResult r = run_fur_scenario(scenario, dir);
  expect_fur_layer_added(r, kCanvas, kCanvas);
  const double reach = strand_reach(kCanvas);
  EXPECT_GT(fur_cover(r.fur, selection, reach, kLeft + int(reach)), 0.5);
  EXPECT_EQ(fur_pixels_where(r.fur, [&](int x, int y) {
              return !selection.contains(x, y, reach) || x < kLeft - reach || y < kTop - reach;
            }),
            0);
}

TEST(Plugin, DensityChannelBlackOnTheLeftHalfGrowsNoFurThere) {
  ScratchDir dir;
  FurScenario scenario{.photo = sphere_photo(dir, SampleFormat::png8),
                       .selection = kSelection,
                       .density_channel = "(fur-test-half-black-channel image)"};
  const FurScenarioResult r = run_fur_scenario(scenario, dir);
  expect_fur_layer_added(r, kSize, kSize, 1);
  const double reach = strand_reach(kSize);
  EXPECT_EQ(fur_pixels_where(r.fur, [&](int x, int) { return x < kSize / 2 - reach; }), 0);
  EXPECT_GT(fur_cover(r.fur, kSelection, reach, kSize / 2 + int(reach)), 0.5);
}

}  // namespace
}  // namespace fur::test
