#pragma once
// Settings for a quick look at the same fur: what the plug-in's live preview
// renders while the user moves the sliders, before OK renders in full.

#include "fur/settings.hpp"

namespace fur {

// `full` made quick: `strand_fraction` (0 < f <= 1) of the strands, each
// 1/sqrt(f) times as opaque (at most 1) and wider by what the opacity could
// not make up, so that the fur covers the object about as much as in full;
// one sample a pixel; at most kQuickLights lights from the image
// (kQuickLights when the count comes from `magnitude`), kQuickLightSamples of
// them a strand point; shadow maps of at most kQuickShadowResolution texels a
// side; strands of half the curve segments (quick_segments). Everything else,
// the seed included, stays. Throws fur::Error for f outside (0, 1].
inline constexpr int kQuickLights = 8;
inline constexpr int kQuickLightSamples = 4;
inline constexpr int kQuickShadowResolution = 96;
Settings quick_render_settings(const Settings& full, float strand_fraction);

// The quick strands' curve segments: half of `full`'s hair_segments, but at
// least kQuickMinSegments, and kQuickMinSegments a turn of curl, and never
// more than `full` has. A segment's points are shaded, splatted into every
// shadow map and cut for the camera, so the quick frame's work goes with
// them; the strands stay B-spline curves, as smooth at the preview's size.
inline constexpr int kQuickMinSegments = 4;
int quick_segments(const GrowSettings& full);

}  // namespace fur
