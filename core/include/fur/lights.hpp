#pragma once
// Stage 3: the light, taken from the photo itself (thesis section 4.5.1).

#include <vector>

#include <glm/vec3.hpp>

#include "fur/image.hpp"
#include "fur/settings.hpp"

namespace fur {

// A distant light. World frame: x right, y down, z toward the camera.
struct DirectionalLight {
  glm::vec3 direction;  // unit, from the lit point toward the light
  glm::vec3 color;      // irradiance on a surface facing the light, linear RGB
};

struct LightSet {
  std::vector<DirectionalLight> lights;
};

// The lights of the scene (thesis section 4.5.1), strongest first, then the
// test light when `test_light` is on; every colour is multiplied by `intensity`
// (by 1 when it is auto: see matching_intensity in render.hpp).
//
// Photo: the largest disc centred in the photo (radius R = half the shorter
// edge) is laid onto the hemisphere toward the camera by eqs. 4.38 and 4.39,
// taken at pixel centres: (x_n, y_n) = ((x + 0.5 - x_c) / R, (y + 0.5 - y_c) / R),
// direction normalize(x_n, y_n, 1 - sqrt(x_n^2 + y_n^2)). The photo's centre is
// light from the camera (+z), its upper left light from the upper left front;
// pixels outside the disc are not used. Each disc pixel weighs pi / (pixels in
// the disc), so a photo of constant radiance L gives lights summing to pi L.
//
// Probe (used instead of the photo when given and not empty): equirectangular,
// linear RGB, any size (2:1 is usual). Pixel (x, y) of a W x H probe has
// phi = 2 pi (x + 0.5) / W and theta = pi (y + 0.5) / H and is the direction
// (sin theta sin phi, -cos theta, -sin theta cos phi): the top row is world up
// (-y), the centre (phi = pi) is toward the camera (+z), the left and right
// edges (phi = 0) are the way the camera looks (-z), and a quarter in from the
// left (phi = pi / 2) is world +x. That is a panorama taken at the object
// facing the camera, seen from inside: its left half is on the object's left,
// the camera's right. Each pixel weighs its solid angle
// (2 pi / W)(pi / H) sin theta, so the lights sum to the probe's integral over
// the sphere.
//
// Either map is importance-sampled by median cut (light/median_cut.hpp) into N
// lights: N = light_count when > 0; otherwise
// N = clamp(round(magnitude * mean luminance / max luminance), 1, 1024) over the
// map's pixels (the mean weighted as the pixels are), so flat light gets about
// `magnitude` lights and a few bright sources few. Regions without energy give
// no light: a black photo gives no image lights, and a map with fewer than N lit
// pixels gives fewer than N.
//
// Test light: test_light_xyz is the direction the light travels (the default
// [0, 0, -1] shines from the camera into the scene), so its `direction` is
// -normalize(test_light_xyz); colour test_light_rgb.
LightSet build_lights(const Image& linear_rgb, const LightSettings& settings,
                      const Image* probe = nullptr);

// The factor build_lights applies: `intensity`, or 1 when it is auto (and 0
// for a value that is not a positive number).
float light_intensity(const LightSettings& settings);

// Every light's colour times `factor`.
void scale_lights(LightSet& lights, float factor);

}  // namespace fur
