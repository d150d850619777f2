#pragma once
// Objects of known shape, rendered by the tests themselves, for checking the
// recovered depth against the true height.

#include <glm/vec3.hpp>

#include "fur/image.hpp"
#include "fur/settings.hpp"

namespace fur::test {

struct Scene {
  Image rgb;     // linear light
  Image mask;    // 1 inside the object, anti-aliased edge
  Image height;  // true height toward the camera, 0 outside
};

enum class Shape { sphere, ellipsoid, rounded_box };

// A diffuse object seen orthographically. The light is a uniform sky over the
// camera's hemisphere (radiance albedo (1 + n_z) / 2) when `sun` is zero,
// otherwise a directional sun from `sun` (world frame: x right, y down, z toward
// the camera) plus a weak sky. `texture` adds albedo noise of that amplitude.
Scene render_diffuse(Shape shape, int size, glm::vec3 sun = glm::vec3(0.0f), float texture = 0.0f);

// Pearson correlation of two planes over the pixels where mask > 0.5.
double pearson(const Image& a, const Image& b, const Image& mask);

// Few strands, two samples, two lights, small shadow maps: a whole job that
// renders in a fraction of a second on the tests' small scenes.
Settings few_strand_settings();

}  // namespace fur::test
