#pragma once

#include "depth/object_box.hpp"
#include "fur/image.hpp"
#include "fur/luminance.hpp"

namespace fur {

// Rec. 709 luminance of linear RGB. Values that are not finite or negative count
// as 0, so that no later logarithm or power sees them.
Image luminance(const Image& linear_rgb);
// The same for the pixels of `box` only, as an image of the box's size.
Image luminance(const Image& linear_rgb, const PixelRect& box);

// Smallest and largest value of a plane where the mask is above 0.
struct ValueRange {
  float min = 0.0f;
  float max = 0.0f;
};
ValueRange masked_range(const Image& plane, const Image& mask);

}  // namespace fur
