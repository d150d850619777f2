#pragma once
// render_fur after its shadow maps: the strand points shaded under maps
// built before, then the camera's view. For a caller that keeps the maps
// while only the fur's look changes (the preview's stage cache): the maps
// read the strands, the depth and the lights' directions, not the look.

#include "fur/render.hpp"
#include "render/fur_shadows.hpp"

namespace fur {

// The shadow maps render_fur builds for `scene` at `settings`.
FurShadows scene_shadows(const RenderScene& scene, const Settings& settings, const Progress& progress);

// render_fur of `scene` with `shadows`, which must be scene_shadows of a
// scene with the same strands, depth and lights. An empty layer when there
// are no strands.
FurLayer render_in_shadows(const RenderScene& scene, const FurShadows& shadows, const Settings& settings,
                           const Progress& progress);

}  // namespace fur
