// The preview's frames: add_fur's pipeline on cached results, or one of the
// looks that judge a stage on its own (relief, strands, glass).

#include "fur/preview_session.hpp"

#include <algorithm>
#include <cmath>

#include "fur/error.hpp"
#include "fur/glass.hpp"
#include "fur/preset.hpp"
#include "fur/quick_render.hpp"
#include "fur/relief.hpp"
#include "fur/render.hpp"
#include "fur/strand_preview.hpp"
#include "job/fur_pipeline.hpp"
#include "preview/encode_frame.hpp"
#include "preview/quick_resolution.hpp"
#include "preview/stage_cache.hpp"

namespace fur {
namespace {

// The photo with its own alpha as RGBA, so that fur over a transparent
// background keeps it transparent around the fur.
Image with_alpha(const PreviewInputs& inputs) {
  if (inputs.alpha.empty()) return {};
  if (!inputs.alpha.same_size(inputs.photo) || inputs.alpha.channels != 1 || inputs.photo.channels != 3)
    throw Error("preview: the photo must be RGB and its alpha grey, of one size");
  Image rgba(inputs.photo.width, inputs.photo.height, 4);
  for (std::size_t i = 0; i < rgba.pixel_count(); ++i) {
    for (int c = 0; c < 3; ++c) rgba.pixels[4 * i + c] = inputs.photo.pixels[3 * i + c];
    rgba.pixels[4 * i + 3] = inputs.alpha.pixels[i];
  }
  return rgba;
}

// Lines a few pixels apart, so that a preview-sized picture shows where the
// strands grow and which way they point rather than a solid mat of them.
StrandPreviewStyle readable_strands(const Image& photo) {
  StrandPreviewStyle style;
  style.max_strands = std::max<std::size_t>(1000, photo.pixel_count() / 24);
  return style;
}

}  // namespace

// What the session keeps between calls: the stages' results, and the photo
// with its alpha when it has one.
struct PreviewSession::Cache {
  explicit Cache(const PreviewInputs& inputs)
      : inputs(inputs), photo_with_alpha(with_alpha(inputs)), stages(inputs) {}

  // The linear picture of `view`, before encoding; for the fur view the
  // fur's coverage in `cover` when it is given.
  Image view_image(const Settings& settings, PreviewView view, PreviewPass pass, const Progress& progress,
                   Image* cover = nullptr);
  Image fur_over_photo(StageSource& source, const Settings& settings, const Progress& progress, Image* cover);

  // What fur and glass go over.
  const Image& background() const { return inputs.alpha.empty() ? inputs.photo : photo_with_alpha; }

  const PreviewInputs& inputs;
  const Image photo_with_alpha;  // empty when the photo is opaque
  StageCache stages;
};

Image PreviewSession::Cache::view_image(const Settings& settings, PreviewView view, PreviewPass pass,
                                        const Progress& progress, Image* cover) {
  CachedStages source(stages, pass);
  switch (view) {
    case PreviewView::fur:
      return fur_over_photo(source, settings, progress, cover);
    case PreviewView::relief:
      return render_relief(source.depth(settings, progress));
    case PreviewView::strands:
      return draw_strand_preview(inputs.photo, source.strands(settings, progress), readable_strands(inputs.photo));
    case PreviewView::glass: {
      const DepthField& field = source.depth(settings, progress);
      return layer_over(glass_layer(inputs.photo, inputs.mask, field.depth, settings.glass), background());
    }
  }
  throw Error("preview: unknown view");
}

// add_fur followed by composite_result over the photo, on the cached stages.
Image PreviewSession::Cache::fur_over_photo(StageSource& source, const Settings& settings, const Progress& progress,
                                            Image* cover) {
  const FurRun run = run_fur_stages(source, inputs.photo, &inputs.color, settings, progress);
  progress.check_cancel();
  if (cover) *cover = run.layer.coverage;
  return fur_over(run.lit_scene(), run.colors.bright_spots, run.layer, background(), settings);
}

PreviewFrame photo_frame(const PreviewInputs& inputs) {
  const Image rgba = with_alpha(inputs);
  const Image& photo = rgba.empty() ? inputs.photo : rgba;
  return PreviewFrame{.width = photo.width, .height = photo.height, .rgba = encode_srgb8(photo)};
}

namespace {

// `inputs` at the quick pass's size, or nothing when that is their own.
PreviewInputs quick_inputs_of(const PreviewInputs& inputs) {
  const int shorter = std::min(inputs.photo.width, inputs.photo.height);
  const int width = quick_side(inputs.photo.width, shorter), height = quick_side(inputs.photo.height, shorter);
  if (width == inputs.photo.width && height == inputs.photo.height) return {};
  return downsample_inputs(inputs, width, height);
}

}  // namespace

PreviewSession::PreviewSession(PreviewInputs inputs)
    : inputs_(std::move(inputs)), cache_(std::make_unique<Cache>(inputs_)), quick_inputs_(quick_inputs_of(inputs_)),
      quick_cache_(quick_inputs_.photo.empty() ? nullptr : std::make_unique<Cache>(quick_inputs_)) {}

PreviewSession::~PreviewSession() = default;

PreviewFrame PreviewSession::render(const Settings& settings, PreviewView view, PreviewPass pass,
                                    const Progress& progress) {
  validate_settings(settings);
  const Settings rendered =
      pass == PreviewPass::quick ? quick_render_settings(settings, kPreviewStrandFraction) : settings;
  progress.check_cancel();
  Image linear;
  if (pass == PreviewPass::quick && view == PreviewView::fur && quick_cache_) {
    Image cover;
    const Image small = quick_cache_->view_image(rendered, view, pass, progress, &cover);
    linear = with_enlarged_change(cache_->background(), quick_cache_->background(), small, cover);
  } else {
    linear = cache_->view_image(rendered, view, pass, progress);
  }
  progress.check_cancel();
  return PreviewFrame{.width = linear.width, .height = linear.height, .rgba = encode_srgb8(linear),
                      .view = view, .pass = pass};
}

}  // namespace fur
