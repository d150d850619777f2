#pragma once
// Level of detail by light: a shadow map's cost follows the light it carries.
// The strongest lights keep the full resolution; the dim ones get maps with
// texels kDimTexelFactor times wider, splatted from strands merged at their
// coarser texel, for about kDimTexelFactor^2 less work each. A dim light's
// shadow is a small part of the fur's light, and many of them (the dozens a
// photo gives) sum to a soft occlusion that the coarser maps blur little
// further; a key light keeps its sharp strand shadows.

#include <cstdint>
#include <vector>

#include "fur/lights.hpp"

namespace fur::shadow {

// Twice as wide: the standard benchmark scene (a key light and 64 image
// lights) then renders its fur 48 dB from the one with every map at full
// detail. Three times as wide halved the maps' cost again but came to 45 dB,
// the coarse maps darkening whole stretches of fur, not only single strands.
inline constexpr int kDimTexelFactor = 2;

// Full detail goes to the strongest lights, strongest first, until they carry
// kFullDetailShare of the lights' luminance, but never to a light carrying
// less than kMinFullDetailShare of it. The floor is for the many lights of
// about equal energy that median cut makes of a photo: of the 46 lights of a
// photo at the default settings, keeping the strongest half at full detail
// cost 1.66 s of CPU at 12 megapixels where all coarse cost 1.3 s, for a fur
// layer 53 dB from the full-detail one instead of 48 dB (at 1600 x 1200),
// both well below what a viewer sees: each light's differences come from its
// own direction and mostly average out over the lights. A twentieth of the
// energy or more is a light whose shadows one can tell apart.
inline constexpr double kFullDetailShare = 0.5;
inline constexpr double kMinFullDetailShare = 0.05;

// Per light, 1 where its map keeps the full resolution, by the rule above on
// the luminance of the lights' colours (the earlier of two equal lights
// first). When no light has any luminance, all keep the full resolution.
std::vector<std::uint8_t> full_detail_lights(const std::vector<DirectionalLight>& lights);

}  // namespace fur::shadow
