// render_fur: shadows, shading at the strand points, then the camera's view.

#include "fur/render.hpp"
#include "render/camera_raster.hpp"
#include "render/fur_shadows.hpp"
#include "render/render_in_shadows.hpp"
#include "render/strand_ribbons.hpp"
#include "render/strand_shading.hpp"

namespace fur {
namespace {

FurLayer empty_layer(const DepthField& field) {
  const int width = field.depth.width, height = field.depth.height;
  return FurLayer{Image(width, height, 4), Image(width, height, 1), Image(width, height, 1)};
}

}  // namespace

FurShadows scene_shadows(const RenderScene& scene, const Settings& settings, const Progress& progress) {
  return FurShadows(scene.strands, scene.field, scene.lights.lights, settings.light.shadowmap_resolution,
                    settings.light.deep_shadows, progress);
}

FurLayer render_in_shadows(const RenderScene& scene, const FurShadows& shadows, const Settings& settings,
                           const Progress& progress) {
  FurLayer layer = empty_layer(scene.field);
  if (scene.strands.strand_count() == 0) return layer;
  const BulkVector<glm::vec3> radiance = shade_strand_points(scene, settings, shadows, progress);
  const StrandRibbons ribbons(scene.strands, radiance, settings.render.min_strand_width);
  rasterise_strands(ribbons, scene.field, settings.render.samples, settings.grow.seed, layer, progress);
  return layer;
}

FurLayer render_fur(const RenderScene& scene, const Settings& settings, const Progress& progress) {
  if (scene.strands.strand_count() == 0) return empty_layer(scene.field);
  return render_in_shadows(scene, scene_shadows(scene, settings, progress), settings, progress);
}

}  // namespace fur
