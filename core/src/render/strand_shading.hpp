#pragma once
// The light every strand point sends toward the camera. The camera is
// orthographic and fixed, so each point is shaded once and the renderer
// interpolates along the curve.

#include "fur/bulk_memory.hpp"
#include "fur/render.hpp"
#include "render/fur_shadows.hpp"

namespace fur {

// Radiance toward the camera at every path point (phantom points stay black;
// every other point and the tip shaded, the points between their neighbours'
// mean), from the shading model, the strand's colour (the colour map at its root, or
// the model's default_fur_color) varied per strand (strand_variation), the
// lights (a few chosen per point in proportion to their energy) and the fur
// shadows, which the model sees as each light's transmittance through the fur.
BulkVector<glm::vec3> shade_strand_points(const RenderScene& scene, const Settings& settings,
                                          const FurShadows& shadows, const Progress& progress);

}  // namespace fur
