#include "preview/stage_cache.hpp"

#include <algorithm>

#include "common/debug_check.hpp"
#include "fur/grow.hpp"
#include "preview/settings_equal.hpp"
#include "render/render_in_shadows.hpp"

namespace fur {
namespace {

// build_lights reads the light settings except the shadow maps' and the
// intensity; those are made equal here so that changing them keeps the lights.
Settings light_source_settings(const Settings& settings) {
  Settings reads = settings;
  const LightSettings defaults;
  reads.light.intensity = defaults.intensity;
  reads.light.shadowmap_resolution = defaults.shadowmap_resolution;
  reads.light.deep_shadows = defaults.deep_shadows;
  return reads;
}

}  // namespace

const DepthField& StageCache::depth(const Settings& settings, const Progress& progress) {
  if (depth_.value && same_group(depth_.made_for, settings, &Settings::depth)) return *depth_.value;
  // Into a local first: a cancelled recovery leaves the cache as it was.
  DepthField field = recover_depth(inputs_.photo, inputs_.mask, settings.depth, progress);
  // Strands grown on the old depth stand on a surface that is gone.
  quick_.strands.value.reset();
  full_.strands.value.reset();
  depth_.value = std::move(field);
  depth_.made_for = settings;
  return *depth_.value;
}

const LightSet& StageCache::unit_lights(const Settings& settings, PreviewPass pass) {
  Entry<LightSet>& lights = entries(pass).lights;
  const Settings reads = light_source_settings(settings);  // intensity auto: 1
  if (lights.value && same_group(lights.made_for, reads, &Settings::light)) return *lights.value;
  lights.value = build_lights(inputs_.photo, reads.light);
  lights.made_for = reads;
  return *lights.value;
}

const Strands& StageCache::strands(const Settings& settings, PreviewPass pass, const Progress& progress) {
  const DepthField& field = depth(settings, progress);
  Entry<Strands>& strands = entries(pass).strands;
  if (strands.value && same_group(strands.made_for, settings, &Settings::grow)) return *strands.value;
  // The full pass's strands are freed before growing anew, so that the old
  // and the new need not fit in memory together. The quick pass's, a tenth
  // of them, stay until replaced: freed first, they made the shadows that
  // follow 20 ms slower at 512 x 512 (fresh pages), a tenth of the frame.
  if (pass == PreviewPass::full) strands.value.reset();
  strands.value = grow_fur(field, inputs_.maps, settings.grow, progress);
  strands.made_for = settings;
  entries(pass).strands_grown = ++growths_;
  return *strands.value;
}

const FurShadows& StageCache::shadows(const RenderScene& scene, const Settings& settings, PreviewPass pass,
                                      const Progress& progress) {
  PassEntries& pass_entries = entries(pass);
  ShadowEntry& shadows = pass_entries.shadows;
  FUR_DCHECK(pass_entries.strands.value && &scene.strands == &*pass_entries.strands.value);
  const auto same_light = [](const DirectionalLight& a, const DirectionalLight& b) {
    return a.direction == b.direction && a.color == b.color;
  };
  if (shadows.value && shadows.strands_grown == pass_entries.strands_grown &&
      std::equal(shadows.lights.begin(), shadows.lights.end(), scene.lights.lights.begin(),
                 scene.lights.lights.end(), same_light) &&
      shadows.resolution == settings.light.shadowmap_resolution && shadows.deep == settings.light.deep_shadows)
    return *shadows.value;
  // The old maps go before the new are built, so that both need not fit in
  // memory together; a cancelled build leaves none.
  shadows.value.reset();
  shadows.value.emplace(scene_shadows(scene, settings, progress));
  shadows.strands_grown = pass_entries.strands_grown;
  shadows.lights = scene.lights.lights;
  shadows.resolution = settings.light.shadowmap_resolution;
  shadows.deep = settings.light.deep_shadows;
  return *shadows.value;
}

LightSet CachedStages::lights(const Settings& settings) {
  LightSet lights = cache_.unit_lights(settings, pass_);
  scale_lights(lights, light_intensity(settings.light));
  return lights;
}

}  // namespace fur
