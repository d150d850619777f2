// The stages after depth, lights and strands, in their data-flow order, and
// the chain that runs them all.

#include "job/fur_pipeline.hpp"

#include <algorithm>

#include "common/parallel.hpp"
#include "fur/reflectance.hpp"
#include "render/render_in_shadows.hpp"

namespace fur {

namespace {

// `colors` moved the share `detail` toward the photo's own colour.
void blend_photo_detail(Image& colors, const Image& photo, float detail) {
  detail = std::clamp(detail, 0.0f, 1.0f);
  if (!(detail > 0.0f)) return;
  for_each_row(colors.height, [&](int y) {
    for (int x = 0; x < colors.width; ++x)
      for (int c = 0; c < 3; ++c)
        colors.at(x, y, c) += detail * (std::clamp(photo.at(x, y, c), 0.0f, 1.0f) - colors.at(x, y, c));
  });
}

// The scene the fur is rendered from: the strands coloured by `colors`; when
// they took the photo's colour, auto intensity matches the fur to the
// photo's brightness (not the reflectance's).
RenderScene fur_scene(const DepthField& field, const Strands& strands, const LightSet& lights,
                      const FurColors& colors, const Image& photo) {
  return RenderScene{field, strands, lights, colors.map(), colors.from_photo.empty() ? nullptr : &photo};
}

// render_fur of `scene` (its shadow maps from `stages`), whose lights are
// `lights` at light_intensity; with `intensity` auto, the layer and `lights`
// are then brightened or darkened
// together to match the photo (matching_intensity), so that the surface
// under sparse fur is lit alike. Returns the factor in `found` (1 when the
// intensity is set).
FurLayer render_matched(StageSource& stages, const RenderScene& scene, LightSet& lights, const Settings& settings,
                        const Progress& progress, float& found) {
  FurLayer layer = scene.strands.strand_count() == 0
                       ? render_fur(scene, settings, progress)
                       : render_in_shadows(scene, stages.shadows(scene, settings, progress), settings, progress);
  found = 1.0f;
  if (settings.light.intensity_is_auto()) {
    // Rendered at intensity 1; rendering is linear in the lights.
    found = matching_intensity(layer, scene, settings);
    scale_fur_color(layer, found);
    scale_lights(lights, found);
  }
  return layer;
}

// What the fur goes over: underlying_surface of `background` with the
// photo's bright spots filled from their surroundings (without_bright_spots)
// under the fur, so that a mirrored window does not show between the
// strands: fully where `fur` covers a quarter or more, not at all where there
// is no fur (the photo stays as it is there).
Image surface_under_fur(const Image& background, const RenderScene& scene, const Image& bright_spots,
                        const FurLayer& fur, const Settings& settings) {
  Image surface = without_bright_spots(background, bright_spots);
  for_each_row(surface.height, [&](int y) {
    for (int x = 0; x < surface.width; ++x) {
      const float filled = std::min(1.0f, 4.0f * fur.coverage.at(x, y));
      for (int c = 0; c < surface.channels; ++c)
        surface.at(x, y, c) = background.at(x, y, c) + filled * (surface.at(x, y, c) - background.at(x, y, c));
    }
  });
  return underlying_surface(surface, scene, settings);
}

}  // namespace

FurColors fur_colors(const Image& photo, const Image& mask, const LightSet& lights, const Image* color_map,
                     const Settings& settings) {
  Reflectance split = object_reflectance(photo, mask, lights, settings.depth);
  FurColors colors{.bright_spots = std::move(split.bright_spots)};
  if (color_map && !color_map->empty()) colors.color_map = color_map;
  else if (settings.shade.color_from_photo) {
    colors.from_photo = std::move(split.color);
    blend_photo_detail(colors.from_photo, photo, settings.shade.photo_detail);
  }
  return colors;
}

FurRun run_fur_stages(StageSource& stages, const Image& photo, const Image* color_map, const Settings& settings,
                      const Progress& progress) {
  const DepthField& field = stages.depth(settings, progress);
  LightSet lights = stages.lights(settings);
  FurRun run{.field = field, .strands = stages.strands(settings, progress), .lights = std::move(lights)};
  progress.check_cancel();
  run.colors = fur_colors(photo, field.mask, run.lights, color_map, settings);
  const RenderScene scene = fur_scene(field, run.strands, run.lights, run.colors, photo);
  run.layer = render_matched(stages, scene, run.lights, settings, progress, run.intensity);
  return run;
}

Image fur_over(const RenderScene& scene, const Image& bright_spots, const FurLayer& fur, const Image& background,
               const Settings& settings) {
  return composite_over(fur, surface_under_fur(background, scene, bright_spots, fur, settings));
}

}  // namespace fur
