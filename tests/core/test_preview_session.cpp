// PreviewSession: the dialog's frames, each what the stages alone would give,
// whatever the session has cached from the frames before.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "fur/add_fur.hpp"
#include "fur/error.hpp"
#include "fur/glass.hpp"
#include "fur/preview_session.hpp"
#include "fur/quick_render.hpp"
#include "fur/relief.hpp"
#include "fur/render.hpp"
#include "fur/strand_preview.hpp"
#include "preview/quick_resolution.hpp"
#include "preview_scene.hpp"

namespace fur {
namespace {

using test::kPreviewSize;
using test::preview_inputs;
using test::preview_settings;
using test::srgb8;

PreviewFrame render_fresh(const Settings& settings, PreviewView view, PreviewPass pass) {
  PreviewSession session(preview_inputs());
  return session.render(settings, view, pass);
}

// The bytes of pixel (x, y) of a frame.
const std::uint8_t* pixel(const std::vector<std::uint8_t>& rgba, int x, int y, int width = kPreviewSize) {
  return &rgba[(std::size_t(y) * width + x) * 4];
}

bool same_pixel(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b, int x, int y,
                int width = kPreviewSize) {
  return std::equal(pixel(a, x, y, width), pixel(a, x, y, width) + 4, pixel(b, x, y, width));
}

// How far pixel (x, y)'s centre is from the sphere's centre, in radii.
float radii_from_centre(int x, int y) {
  const float centre = 0.5f * kPreviewSize, radius = 0.4f * kPreviewSize;
  return std::hypot(x + 0.5f - centre, y + 0.5f - centre) / radius;
}

// ---- The fur view -----------------------------------------------------------

TEST(PreviewSession, FullFurFrameIsAddFurOverThePhoto) {
  const PreviewInputs inputs = preview_inputs();
  const Settings settings = preview_settings();
  const PreviewFrame frame = render_fresh(settings, PreviewView::fur, PreviewPass::full);
  EXPECT_EQ(frame.width, kPreviewSize);
  EXPECT_EQ(frame.height, kPreviewSize);
  EXPECT_EQ(frame.view, PreviewView::fur);
  EXPECT_EQ(frame.pass, PreviewPass::full);
  EXPECT_EQ(frame.rgba, test::add_fur_frame(inputs, settings, inputs.photo));
}

// A preview smaller than kMinHalfQuickSide renders its quick pass at its own size.
TEST(PreviewSession, QuickFurFrameIsAddFurWithQuickSettings) {
  static_assert(kPreviewSize < kMinHalfQuickSide);
  const PreviewInputs inputs = preview_inputs();
  const Settings settings = preview_settings();
  const PreviewFrame frame = render_fresh(settings, PreviewView::fur, PreviewPass::quick);
  EXPECT_EQ(frame.pass, PreviewPass::quick);
  const Settings quick = quick_render_settings(settings, kPreviewStrandFraction);
  EXPECT_EQ(frame.rgba, test::add_fur_frame(inputs, quick, inputs.photo));
  EXPECT_NE(frame.rgba, render_fresh(settings, PreviewView::fur, PreviewPass::full).rgba);
}

// A larger one renders it at half its size, the photo kept at its own: the
// frame is add_fur's with the quick settings on the halved inputs, its change
// to the halved photo enlarged onto the photo (with_enlarged_change).
TEST(PreviewSession, QuickFurFrameOfALargePreviewIsRenderedAtHalfItsSize) {
  constexpr int kSize = kMinHalfQuickSide, kHalf = kSize / 2;
  ASSERT_EQ(quick_side(kSize, kSize), kHalf);
  const PreviewInputs inputs = preview_inputs(kSize);
  const Settings settings = preview_settings();
  PreviewSession session(inputs);
  const PreviewFrame frame = session.render(settings, PreviewView::fur, PreviewPass::quick);
  ASSERT_EQ(frame.width, kSize);

  const PreviewInputs half = downsample_inputs(inputs, kHalf, kHalf);
  const FurJob job{.photo = half.photo, .mask = half.mask, .maps = half.maps,
                   .settings = quick_render_settings(settings, kPreviewStrandFraction)};
  const FurResult result = add_fur(job);
  const Image expected =
      with_enlarged_change(inputs.photo, half.photo, composite_result(job, result, half.photo), result.layer.coverage);
  EXPECT_EQ(frame.rgba, srgb8(expected));
  // The corners, beyond any fur, are the photo's own pixels.
  const std::vector<std::uint8_t> photo = srgb8(inputs.photo);
  for (const int at : {0, kSize - 1})
    for (const int y : {0, kSize - 1}) EXPECT_TRUE(same_pixel(frame.rgba, photo, at, y, kSize)) << at << ", " << y;
}

// full + the enlarged change, less full's own detail where the fur covers:
// a 4 x 1 picture from 2 x 1 ones, by hand. Small pixel centres 0.5 and 1.5
// are at large x = 0.5 and 2.5: the large centres read the small ones at
// (clamped) 0, 0.25, 0.75 and 1.
TEST(QuickResolution, EnlargesTheChangeAndHidesTheDetailUnderTheFur) {
  Image full(4, 1, 1), before(2, 1, 1), after(2, 1, 1), cover(2, 1, 1);
  full.pixels = {0.1f, 0.3f, 0.5f, 0.7f};
  before.pixels = {0.2f, 0.4f};
  after.pixels = {0.2f, 0.8f};
  cover.pixels = {0.0f, 0.5f};
  const Image out = with_enlarged_change(full, before, after, cover);
  EXPECT_EQ(out.at(0, 0), 0.1f);  // no change, no cover: exactly full
  // change 0.1, cover 0.125, before 0.25: 0.3 + 0.1 - 0.05 * 0.125
  EXPECT_NEAR(out.at(1, 0), 0.39375f, 1e-6f);
  EXPECT_NEAR(out.at(2, 0), 0.74375f, 1e-6f);  // 0.5 + 0.3 - 0.15 * 0.375
  EXPECT_NEAR(out.at(3, 0), 0.95f, 1e-6f);     // 0.7 + 0.4 - 0.3 * 0.5
  cover.pixels = {1.0f, 1.0f};  // opaque fur: the enlarged after alone
  EXPECT_NEAR(with_enlarged_change(full, before, after, cover).at(2, 0), 0.2f + 0.75f * 0.6f, 1e-6f);
  EXPECT_THROW(with_enlarged_change(full, before, Image(3, 1, 1), cover), Error);
}

TEST(PreviewSession, FurCoversTheObjectAndLeavesTheFarBackgroundAlone) {
  Settings settings = preview_settings();
  // Light fur on the grey object: where it covers shows.
  settings.shade.color_from_photo = false;
  settings.shade.fur_diffuse_r = settings.shade.fur_diffuse_g = settings.shade.fur_diffuse_b = 0.9f;
  const std::vector<std::uint8_t> photo = srgb8(preview_inputs().photo);
  // Beyond a strand's length (and a pixel of anti-aliasing) from the
  // silhouette no fur reaches.
  const float reach = 1.0f + (settings.grow.hair_length * kPreviewSize + 2.0f) / (0.4f * kPreviewSize);
  double change[2] = {};  // the mean change of a colour inside the object, by pass
  for (PreviewPass pass : {PreviewPass::quick, PreviewPass::full}) {
    const PreviewFrame frame = render_fresh(settings, PreviewView::fur, pass);
    int inside = 0, furry = 0;
    for (int y = 0; y < kPreviewSize; ++y)
      for (int x = 0; x < kPreviewSize; ++x) {
        EXPECT_EQ(pixel(frame.rgba, x, y)[3], 255);
        const float r = radii_from_centre(x, y);
        if (r > reach) {
          EXPECT_TRUE(same_pixel(frame.rgba, photo, x, y)) << x << ", " << y;
        } else if (r < 0.9f) {
          ++inside;
          furry += !same_pixel(frame.rgba, photo, x, y);
          for (int c = 0; c < 3; ++c) change[int(pass)] += std::abs(pixel(frame.rgba, x, y)[c] - pixel(photo, x, y)[c]);
        }
      }
    EXPECT_GT(furry, inside / 2) << (pass == PreviewPass::quick ? "quick" : "full");
    change[int(pass)] /= 3.0 * inside;
  }
  // A tenth of the strands, thicker and more opaque, cover about as much.
  EXPECT_GT(change[0], 5.0);
  EXPECT_NEAR(change[0], change[1], 0.3 * change[1]);
}

TEST(PreviewSession, KeepsThePhotosAlphaAndAddsTheFurs) {
  PreviewInputs inputs = preview_inputs();
  // The object cut out of a transparent background, a little inside its silhouette.
  inputs.alpha = Image(kPreviewSize, kPreviewSize, 1);
  for (int y = 0; y < kPreviewSize; ++y)
    for (int x = 0; x < kPreviewSize; ++x) inputs.alpha.at(x, y) = radii_from_centre(x, y) < 0.95f ? 1.0f : 0.0f;
  Image rgba(kPreviewSize, kPreviewSize, 4);
  for (std::size_t i = 0; i < rgba.pixel_count(); ++i) {
    for (int c = 0; c < 3; ++c) rgba.pixels[4 * i + c] = inputs.photo.pixels[3 * i + c];
    rgba.pixels[4 * i + 3] = inputs.alpha.pixels[i];
  }
  const Settings settings = preview_settings();
  PreviewSession session(inputs);
  const PreviewFrame frame = session.render(settings, PreviewView::fur, PreviewPass::full);
  EXPECT_EQ(frame.rgba, test::add_fur_frame(inputs, settings, rgba));
  EXPECT_EQ(pixel(frame.rgba, 0, 0)[3], 0);
  EXPECT_EQ(pixel(frame.rgba, kPreviewSize / 2, kPreviewSize / 2)[3], 255);
  // Fur that grows out over the transparent background is partly opaque there.
  int fur_over_nothing = 0;
  for (int y = 0; y < kPreviewSize; ++y)
    for (int x = 0; x < kPreviewSize; ++x) {
      const std::uint8_t a = pixel(frame.rgba, x, y)[3];
      if (inputs.alpha.at(x, y) == 0.0f && a > 0 && a < 255) ++fur_over_nothing;
    }
  EXPECT_GT(fur_over_nothing, 20);
}

TEST(PreviewSession, SameInputsAndSettingsGiveTheSameFrames) {
  const Settings settings = preview_settings();
  for (PreviewPass pass : {PreviewPass::quick, PreviewPass::full})
    EXPECT_EQ(render_fresh(settings, PreviewView::fur, pass).rgba,
              render_fresh(settings, PreviewView::fur, pass).rgba);
}

// ---- What the session keeps -------------------------------------------------

struct SettingChange {
  std::string name;
  std::function<void(Settings&)> apply;
  bool shows_in_quick = true;  // false: the quick pass overrides it
};

void PrintTo(const SettingChange& change, std::ostream* out) { *out << change.name; }

class PreviewSessionChange : public testing::TestWithParam<std::tuple<SettingChange, PreviewPass>> {};

// A session that rendered the settings before a change renders the changed
// ones as a fresh session does, and the change shows.
TEST_P(PreviewSessionChange, GivesTheFrameOfAFreshSession) {
  const auto& [change, pass] = GetParam();
  const Settings before = preview_settings();
  Settings after = before;
  change.apply(after);
  PreviewSession session(preview_inputs());
  const PreviewFrame first = session.render(before, PreviewView::fur, pass);
  const PreviewFrame changed = session.render(after, PreviewView::fur, pass);
  if (pass == PreviewPass::full || change.shows_in_quick) {
    EXPECT_NE(changed.rgba, first.rgba) << "the change does not show";
  }
  EXPECT_EQ(changed.rgba, render_fresh(after, PreviewView::fur, pass).rgba);
  // And back: what was kept for the first settings is gone or still right.
  EXPECT_EQ(session.render(before, PreviewView::fur, pass).rgba, first.rgba);
}

const SettingChange kChanges[] = {
    {"depth", [](Settings& s) { s.depth.shape_prior = 0.1f; }},
    {"depth_auto", [](Settings& s) { s.depth.l_hmax = 0.5f; }},
    {"grow_length", [](Settings& s) { s.grow.hair_length = 0.06f; }},
    {"grow_seed", [](Settings& s) { s.grow.seed = 7; }},
    {"opacity", [](Settings& s) { s.grow.fur_opacity = 0.9f; }},
    {"light_count", [](Settings& s) { s.light.light_count = 5; }},
    {"test_light", [](Settings& s) { s.light.test_light = true; }},
    {"intensity", [](Settings& s) { s.light.intensity = 3.0f; }},
    {"shadows", [](Settings& s) { s.light.deep_shadows = false; }},
    {"shade", [](Settings& s) { s.shade.color_from_photo = false, s.shade.fur_diffuse_r = 0.9f; }},
    {"model", [](Settings& s) { s.shade.lighting_model = LightingModel::PhysicallyBased; }},
    {"samples", [](Settings& s) { s.render.samples = 4; }, false},
    {"surface", [](Settings& s) { s.surface.paint_over_underlying = false; }},
};

INSTANTIATE_TEST_SUITE_P(
    Settings, PreviewSessionChange,
    testing::Combine(testing::ValuesIn(kChanges), testing::Values(PreviewPass::quick, PreviewPass::full)),
    [](const auto& info) {
      return std::get<0>(info.param).name + (std::get<1>(info.param) == PreviewPass::quick ? "_quick" : "_full");
    });

// The stages a frame reported progress for.
std::vector<std::string> stages_of(PreviewSession& session, const Settings& settings, PreviewPass pass) {
  std::vector<std::string> stages;
  const Progress progress(
      [&](std::string_view stage, double) {
        if (stages.empty() || stages.back() != stage) stages.emplace_back(stage);
      },
      nullptr);
  session.render(settings, PreviewView::fur, pass, progress);
  return stages;
}

bool has(const std::vector<std::string>& stages, std::string_view stage) {
  return std::find(stages.begin(), stages.end(), stage) != stages.end();
}

// The shadow maps read the strands, the depth and the lights: a change of
// the fur's look renders under the maps of the frame before, a change of the
// lights or of the maps' own settings builds them again.
TEST(PreviewSession, KeepsTheShadowMapsWhileTheyStayRight) {
  for (const PreviewPass pass : {PreviewPass::quick, PreviewPass::full}) {
    PreviewSession session(preview_inputs());
    Settings settings = preview_settings();
    EXPECT_TRUE(has(stages_of(session, settings, pass), "shadowing fur"));
    settings.shade.strand_variation = 0.3f;
    settings.shade.fur_diffuse_g = 0.2f;
    const std::vector<std::string> look = stages_of(session, settings, pass);
    EXPECT_TRUE(has(look, "shading fur"));
    EXPECT_FALSE(has(look, "shadowing fur"));
    settings.light.intensity = 2.0f;  // every light brighter: the maps are those of other lights
    EXPECT_TRUE(has(stages_of(session, settings, pass), "shadowing fur"));
    settings.grow.seed = 11;
    EXPECT_TRUE(has(stages_of(session, settings, pass), "shadowing fur"));
    settings.light.deep_shadows = false;
    EXPECT_TRUE(has(stages_of(session, settings, pass), "shadowing fur"));
  }
}

TEST(PreviewSession, KeepsEachPassApartAcrossChanges) {
  const Settings before = preview_settings();
  Settings after = before;
  after.depth.shape_prior = 0.1f;  // drops the strands of both passes
  Settings longer = after;
  longer.grow.hair_length = 0.05f;
  PreviewSession session(preview_inputs());
  session.render(before, PreviewView::fur, PreviewPass::full);
  session.render(before, PreviewView::fur, PreviewPass::quick);
  EXPECT_EQ(session.render(after, PreviewView::fur, PreviewPass::quick).rgba,
            render_fresh(after, PreviewView::fur, PreviewPass::quick).rgba);
  EXPECT_EQ(session.render(after, PreviewView::fur, PreviewPass::full).rgba,
            render_fresh(after, PreviewView::fur, PreviewPass::full).rgba);
  EXPECT_EQ(session.render(longer, PreviewView::fur, PreviewPass::quick).rgba,
            render_fresh(longer, PreviewView::fur, PreviewPass::quick).rgba);
  EXPECT_EQ(session.render(after, PreviewView::fur, PreviewPass::full).rgba,
            render_fresh(after, PreviewView::fur, PreviewPass::full).rgba);
}

TEST(PreviewSession, ACancelledFrameLeavesNothingStale) {
  const Settings before = preview_settings();
  Settings after = before;
  after.depth.shape_prior = 0.1f;
  after.grow.hair_length = 0.05f;
  const std::vector<std::uint8_t> expected = render_fresh(after, PreviewView::fur, PreviewPass::full).rgba;
  // Cancelled at the k-th report of progress, for ever later k, until a
  // render runs to its end: every stage is cut off somewhere.
  for (int cancel_at = 1;; cancel_at *= 2) {
    PreviewSession session(preview_inputs());
    session.render(before, PreviewView::fur, PreviewPass::full);
    std::atomic<bool> cancel{false};
    std::atomic<int> reports{0};
    const Progress progress([&](std::string_view, double) { cancel = ++reports >= cancel_at; }, &cancel);
    try {
      session.render(after, PreviewView::fur, PreviewPass::full, progress);
      break;
    } catch (const Cancelled&) {
    }
    ASSERT_EQ(session.render(after, PreviewView::fur, PreviewPass::full).rgba, expected) << cancel_at;
    ASSERT_LT(cancel_at, 1 << 20);
  }
}

TEST(PreviewSession, StopsWhenCancelled) {
  PreviewSession session(preview_inputs());
  const std::atomic<bool> cancel{true};
  for (PreviewView view : {PreviewView::fur, PreviewView::relief, PreviewView::strands, PreviewView::glass})
    EXPECT_THROW(session.render(preview_settings(), view, PreviewPass::quick, Progress({}, &cancel)), Cancelled);
}

// ---- Errors -----------------------------------------------------------------

TEST(PreviewSession, RefusesSettingsThatDoNotValidate) {
  Settings settings = preview_settings();
  settings.grow.g_x = settings.grow.g_y = settings.grow.g_z = 0.0f;
  PreviewSession session(preview_inputs());
  EXPECT_THROW(session.render(settings, PreviewView::fur, PreviewPass::quick), Error);
}

TEST(PreviewSession, AnEmptyMaskIsAnError) {
  PreviewInputs inputs = preview_inputs();
  inputs.mask = Image(kPreviewSize, kPreviewSize, 1, 0.0f);
  PreviewSession session(inputs);
  EXPECT_THROW(session.render(preview_settings(), PreviewView::fur, PreviewPass::quick), Error);
}

TEST(PreviewSession, RefusesAnAlphaOfAnotherSize) {
  PreviewInputs inputs = preview_inputs();
  inputs.alpha = Image(kPreviewSize, kPreviewSize / 2, 1, 1.0f);
  EXPECT_THROW(PreviewSession session(inputs), Error);
}

// ---- The other views --------------------------------------------------------

TEST(PreviewSession, ReliefViewIsTheRecoveredDepthLitAndTurned) {
  const PreviewInputs inputs = preview_inputs();
  const Settings settings = preview_settings();
  const PreviewFrame frame = render_fresh(settings, PreviewView::relief, PreviewPass::quick);
  EXPECT_EQ(frame.view, PreviewView::relief);
  EXPECT_EQ(frame.width, kPreviewSize);
  EXPECT_EQ(frame.height, kPreviewSize);
  EXPECT_EQ(frame.rgba, srgb8(render_relief(recover_depth(inputs.photo, inputs.mask, settings.depth))));
}

TEST(PreviewSession, StrandsViewDrawsThePassesStrands) {
  const PreviewInputs inputs = preview_inputs();
  const Settings settings = preview_settings();
  const DepthField field = recover_depth(inputs.photo, inputs.mask, settings.depth);
  for (PreviewPass pass : {PreviewPass::quick, PreviewPass::full}) {
    const Settings grown = pass == PreviewPass::quick ? quick_render_settings(settings, kPreviewStrandFraction) : settings;
    const Strands strands = grow_fur(field, inputs.maps, grown.grow);
    const PreviewFrame frame = render_fresh(settings, PreviewView::strands, pass);
    // A strand for every 24 pixels at most: lines that can be told apart.
    StrandPreviewStyle style;
    style.max_strands = std::max<std::size_t>(1000, inputs.photo.pixel_count() / 24);
    EXPECT_LT(style.max_strands, strands.strand_count()) << "the test should thin the strands";
    EXPECT_EQ(frame.rgba, srgb8(draw_strand_preview(inputs.photo, strands, style)));
  }
  EXPECT_NE(render_fresh(settings, PreviewView::strands, PreviewPass::quick).rgba,
            render_fresh(settings, PreviewView::strands, PreviewPass::full).rgba);
}

TEST(PreviewSession, GlassViewChangesTheObjectOnly) {
  const PreviewInputs inputs = preview_inputs();
  Settings settings = preview_settings();
  settings.glass.glass_tint_g = 0.5f;
  const PreviewFrame frame = render_fresh(settings, PreviewView::glass, PreviewPass::full);
  const std::vector<std::uint8_t> photo = srgb8(inputs.photo);
  int inside = 0, changed = 0;
  for (int y = 0; y < kPreviewSize; ++y)
    for (int x = 0; x < kPreviewSize; ++x) {
      const float m = inputs.mask.at(x, y);
      if (m == 0.0f) {
        EXPECT_TRUE(same_pixel(frame.rgba, photo, x, y)) << x << ", " << y;
      }
      if (m == 1.0f) ++inside, changed += !same_pixel(frame.rgba, photo, x, y);
      EXPECT_EQ(pixel(frame.rgba, x, y)[3], 255);
    }
  EXPECT_GT(changed, inside * 9 / 10);
  const DepthField field = recover_depth(inputs.photo, inputs.mask, settings.depth);
  EXPECT_EQ(frame.rgba,
            srgb8(layer_over(glass_layer(inputs.photo, inputs.mask, field.depth, settings.glass), inputs.photo)));
}

TEST(PreviewSession, ViewsAfterOneAnotherShareTheDepth) {
  // The same session through every view and back gives what fresh sessions give.
  const Settings settings = preview_settings();
  PreviewSession session(preview_inputs());
  for (PreviewView view : {PreviewView::strands, PreviewView::relief, PreviewView::glass, PreviewView::fur})
    for (PreviewPass pass : {PreviewPass::quick, PreviewPass::full})
      EXPECT_EQ(session.render(settings, view, pass).rgba, render_fresh(settings, view, pass).rgba);
}

}  // namespace
}  // namespace fur
