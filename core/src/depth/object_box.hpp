#pragma once
// The part of the frame the depth recovery works on: the mask's bounding box
// with a ring of outside pixels. Nothing outside it reaches the depth (it is 0
// there), so the luminance, filtering and distance planes need only the box;
// on a photo whose object covers a third of the frame that is well under half
// of the pixels to compute and of the memory to touch.

#include "common/pixel_rect.hpp"
#include "fur/image.hpp"

namespace fur {

// The bounding box of the mask's pixels above 0, grown by `margin` pixels on
// each side and clipped to the frame; empty for an empty mask.
PixelRect object_box(const Image& mask, int margin);

// The box's pixels of `image`, all channels, as an image of the box's size.
Image crop(const Image& image, const PixelRect& box);

}  // namespace fur
