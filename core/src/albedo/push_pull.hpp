#pragma once
// Filling holes in an image from their surroundings by push-pull (Gortler et
// al. 1996, "The Lumigraph", section 3.2): the known pixels are averaged down
// a pyramid of halving resolution until every coarse pixel knows something,
// then each level is filled from the one below where it knew too little.

#include "fur/image.hpp"

namespace fur {

// `image` (any channels) with every pixel of weight below 1 blended toward
// the smooth interpolation of its surroundings: a pixel of weight w keeps w of
// its own value. `weights`: 1 channel, same size, in [0, 1] (0 unknown). An
// image without any weight is returned as it is.
Image push_pull_fill(Image image, Image weights);

}  // namespace fur
