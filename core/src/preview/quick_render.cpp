#include "fur/quick_render.hpp"

#include <algorithm>
#include <cmath>

#include "fur/error.hpp"

namespace fur {

int quick_segments(const GrowSettings& full) {
  const int curled = full.curl > 0.0f ? static_cast<int>(std::ceil(kQuickMinSegments * full.curl_turns)) : 0;
  return std::min(full.hair_segments, std::max({kQuickMinSegments, curled, full.hair_segments / 2}));
}

Settings quick_render_settings(const Settings& full, float strand_fraction) {
  if (!(strand_fraction > 0.0f && strand_fraction <= 1.0f))
    throw Error("quick render: the strand fraction must be in (0, 1]");
  Settings quick = full;
  // Coverage goes with strands x width x opacity: the thinned strands make up
  // for their number half in opacity (as far as opacity goes, to 1) and the
  // rest in width.
  const float opacity_gain =
      full.grow.fur_opacity > 0.0f ? std::min(1.0f, full.grow.fur_opacity / std::sqrt(strand_fraction)) / full.grow.fur_opacity : 1.0f;
  quick.grow.hair_density = full.grow.hair_density * strand_fraction;
  quick.grow.hair_width = full.grow.hair_width / (strand_fraction * opacity_gain);
  quick.grow.fur_opacity = full.grow.fur_opacity * opacity_gain;
  quick.grow.hair_segments = quick_segments(full.grow);
  quick.render.samples = 1;
  quick.render.light_samples = std::min(full.render.light_samples, kQuickLightSamples);
  quick.light.light_count = full.light.light_count > 0 ? std::min(full.light.light_count, kQuickLights) : kQuickLights;
  quick.light.shadowmap_resolution = std::min(full.light.shadowmap_resolution, kQuickShadowResolution);
  return quick;
}

}  // namespace fur
