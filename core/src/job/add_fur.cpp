// The stages of the job in their data-flow order (DESIGN.md, "Data flow").

#include "fur/add_fur.hpp"

namespace fur {
namespace {

RenderScene scene_of(const FurJob& job, const FurResult& result) {
  return RenderScene{result.field, result.strands, result.lights,
                     fur_colors(job.photo, job.color_map, job.settings)};
}

}  // namespace

const Image* fur_colors(const Image& photo, const Image* color_map, const Settings& settings) {
  if (color_map && !color_map->empty()) return color_map;
  return settings.shade.color_from_photo ? &photo : nullptr;
}

FurLayer render_matched(const RenderScene& scene, LightSet& lights, const Settings& settings,
                        const Progress& progress, float* found) {
  FurLayer layer = render_fur(scene, settings, progress);
  float intensity = 1.0f;
  if (settings.light.intensity_is_auto()) {
    // Rendered at intensity 1; rendering is linear in the lights.
    intensity = matching_intensity(layer, scene, settings);
    scale_fur_color(layer, intensity);
    scale_lights(lights, intensity);
  }
  if (found) *found = intensity;
  return layer;
}

FurResult add_fur(const FurJob& job, const Progress& progress) {
  const Settings& s = job.settings;
  FurResult result;
  result.field = recover_depth(job.photo, job.mask, s.depth, progress);
  result.strands = grow_fur(result.field, job.maps, s.grow, s.shade.fur_opacity, progress);
  result.lights = build_lights(job.photo, s.light, job.light_probe);
  result.layer = render_matched(scene_of(job, result), result.lights, s, progress, &result.intensity);
  return result;
}

Image composite_result(const FurJob& job, const FurResult& result, const Image& background) {
  return composite_over(result.layer, underlying_surface(background, scene_of(job, result), job.settings));
}

}  // namespace fur
