#pragma once
// The part of the frame the depth recovery works on: the mask's bounding box
// with a ring of outside pixels. Nothing outside it reaches the depth (it is 0
// there), so the luminance, filtering and distance planes need only the box;
// on a photo whose object covers a third of the frame that is well under half
// of the pixels to compute and of the memory to touch.

#include "fur/image.hpp"

namespace fur {

// The half-open pixel rectangle [x0, x1) x [y0, y1) of a frame.
struct ObjectBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;

  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
  bool empty() const { return width() <= 0 || height() <= 0; }
};

// The bounding box of the mask's pixels above 0, grown by `margin` pixels on
// each side and clipped to the frame; empty for an empty mask.
ObjectBox object_box(const Image& mask, int margin);

// The box's pixels of `image`, all channels, as an image of the box's size.
Image crop(const Image& image, const ObjectBox& box);

}  // namespace fur
