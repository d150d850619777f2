// Stage 3: the lights (thesis section 4.5.1).

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "fur/lights.hpp"
#include "light/hemisphere_map.hpp"
#include "light/median_cut.hpp"
#include "light/probe_map.hpp"

namespace fur {

namespace {

constexpr int max_image_lights = 1024;

// How many lights to cut the map into. light_count, when set, is taken as it
// is. Otherwise the thesis's `magnitude` decides, through the map's dynamic
// range: N = round(magnitude * mean luminance / max luminance), clamped to
// [1, 1024]. Flat, LDR-like light (mean near max) gets about `magnitude` lights
// to render it smoothly; a few bright sources on a dark ground (mean far below
// max) get few, since a few lights then carry nearly all the energy.
int image_light_count(const LuminanceStats& stats, const LightSettings& settings) {
  if (settings.light_count > 0) return settings.light_count;
  const double wanted = double(settings.magnitude) * stats.mean / stats.max;
  if (!std::isfinite(wanted)) return 1;
  return int(std::clamp(std::round(wanted), 1.0, double(max_image_lights)));
}

std::vector<DirectionalLight> image_lights(const LightMap& map, const LightSettings& settings) {
  const LuminanceStats stats = luminance_stats(map);
  if (!(stats.max > 0.0)) return {};  // a black map lights nothing
  return median_cut(map, image_light_count(stats, settings));
}

// validate_settings keeps these in range; the guards only make sure that no
// light is ever negative or NaN.
float clean_factor(float v) { return std::isfinite(v) && v > 0.0f ? v : 0.0f; }

// The table's test_light_xyz is "the direction vector of the distant test
// light", its default [0, 0, -1] a light shining from the camera into the
// scene: the direction the light travels. A DirectionalLight stores the way
// toward the light, the negation. A zero vector (refused by
// validate_settings) falls back to that default.
DirectionalLight test_light(const LightSettings& s) {
  glm::vec3 travel(s.test_light_x, s.test_light_y, s.test_light_z);
  const float length = glm::length(travel);
  if (!(length > 0.0f) || !std::isfinite(length)) travel = {0.0f, 0.0f, -1.0f};
  else travel /= length;
  const glm::vec3 color(clean_factor(s.test_light_r), clean_factor(s.test_light_g),
                        clean_factor(s.test_light_b));
  return {-travel, color};
}

}  // namespace

LightSet build_lights(const Image& linear_rgb, const LightSettings& settings, const Image* probe) {
  LightSet set;
  if (probe && !probe->empty()) set.lights = image_lights(ProbeMap(*probe), settings);
  else if (!linear_rgb.empty()) set.lights = image_lights(HemisphereMap(linear_rgb), settings);
  if (settings.test_light) set.lights.push_back(test_light(settings));
  scale_lights(set, light_intensity(settings));
  return set;
}

float light_intensity(const LightSettings& settings) {
  // Auto intensity is found once the fur is rendered (matching_intensity): 1 until then.
  return settings.intensity_is_auto() ? 1.0f : clean_factor(settings.intensity);
}

void scale_lights(LightSet& lights, float factor) {
  for (DirectionalLight& light : lights.lights) light.color *= factor;
}

}  // namespace fur
