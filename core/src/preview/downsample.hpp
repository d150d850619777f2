#pragma once
// The area-averaging box filter that shrinks a host's inputs to the preview's
// size.

#include "fur/image.hpp"

namespace fur {

// `image` (any channel count) shrunk to width x height (1 <= width <=
// image.width, likewise height): each output pixel is the mean of the input
// area it covers, the input pixels cut by its edges weighted by the part of
// them inside, so that any ratio, whole or not, gives exact area means. An
// empty image stays empty. Throws fur::Error for a size out of range.
Image box_downsample(const Image& image, int width, int height);

}  // namespace fur
