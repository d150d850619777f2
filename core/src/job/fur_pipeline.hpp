#pragma once
// The chain of stages that makes the fur, written once for the whole job
// (add_fur) and for the dialog's live preview: depth, lights and strands
// from a StageSource, then the fur's colours, the render at the matched
// intensity and, for the composite, the surface under the fur.

#include "fur/add_fur.hpp"
#include "fur/depth.hpp"
#include "fur/image.hpp"
#include "fur/lights.hpp"
#include "fur/progress.hpp"
#include "fur/render.hpp"
#include "fur/settings.hpp"
#include "fur/strands.hpp"
#include "render/fur_shadows.hpp"

namespace fur {

// Where the chain takes the first stages' results from. add_fur computes
// each afresh; the preview's stage cache (preview/stage_cache.hpp) hands back
// what it kept while the settings a stage reads are unchanged. A source
// knows its own photo, mask and maps.
class StageSource {
 public:
  virtual ~StageSource() = default;
  // The depth recovered for settings.depth.
  virtual const DepthField& depth(const Settings& settings, const Progress& progress) = 0;
  // The lights for settings.light at light_intensity (1 when auto: the
  // render matches it afterwards).
  virtual LightSet lights(const Settings& settings) = 0;
  // The strands grown for settings.grow on depth()'s field.
  virtual const Strands& strands(const Settings& settings, const Progress& progress) = 0;
  // The shadow maps of `scene` (depth(), strands() and lights at settings'
  // intensity) at settings' shadow map resolution and kind.
  virtual const FurShadows& shadows(const RenderScene& scene, const Settings& settings, const Progress& progress) = 0;
};

// What one run of the chain made. The field and the strands are the
// source's, so the run lives no longer than its source's results do.
struct FurRun {
  const DepthField& field;
  const Strands& strands;
  LightSet lights;         // at the intensity the fur was rendered at
  FurColors colors;
  FurLayer layer;
  float intensity = 1.0f;  // found when `intensity` is auto, else 1

  // The surface under the fur needs the shape and the lights, not the fur's colours.
  RenderScene lit_scene() const { return RenderScene{field, strands, lights}; }
};

// Depth, lights and strands from `stages`, then fur_colors (the colour map
// when given and not empty, else the photo's colours as the settings say)
// and render_fur at the intensity that matches the photo when it is auto.
// Throws fur::Error for bad input and fur::Cancelled on cancel.
FurRun run_fur_stages(StageSource& stages, const Image& photo, const Image* color_map, const Settings& settings,
                      const Progress& progress);

// The fur layer over `background` (3 channels, or RGBA with straight alpha):
// composite_over onto surface_under_fur, as the furry photo shows it.
Image fur_over(const RenderScene& scene, const Image& bright_spots, const FurLayer& fur, const Image& background,
               const Settings& settings);

}  // namespace fur
