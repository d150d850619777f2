#pragma once
// A small scene for the preview's tests, and the frames the preview should
// show computed the long way, from the stages themselves.

#include <cstdint>
#include <vector>

#include "fur/image.hpp"
#include "fur/preview_session.hpp"
#include "fur/settings.hpp"

namespace fur::test {

inline constexpr int kPreviewSize = 64;

// A sun-lit sphere of radius 0.4 * size in the middle of a grey ground.
PreviewInputs preview_inputs(int size = kPreviewSize);

// Few strands, few samples and lights: quick to render at both passes.
Settings preview_settings();

// The add_fur result over `background` (RGB, or RGBA with straight alpha),
// as a host would render it with OK, encoded as the frame says.
std::vector<std::uint8_t> add_fur_frame(const PreviewInputs& inputs, const Settings& settings,
                                        const Image& background);

// `linear` (3 or 4 channels) as 8-bit sRGB RGBA, alpha 255 without its own.
std::vector<std::uint8_t> srgb8(const Image& linear);

// The largest difference of two frames' bytes (255 for frames of different sizes).
int largest_difference(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b);

}  // namespace fur::test
