#pragma once
// A linear-light picture as the 8-bit sRGB RGBA a host's preview shows.

#include <cstdint>
#include <vector>

#include "fur/image.hpp"

namespace fur {

// `linear`: 3 channels (opaque) or 4 with straight alpha. Colour through the
// sRGB curve, alpha as it is, each scaled to 0..255, rounded and clamped.
std::vector<std::uint8_t> encode_srgb8(const Image& linear);

}  // namespace fur
