#pragma once
// Edge-preserving smoothing on a bilateral grid (Chen, Paris and Durand 2007;
// thesis section 4.2.3, eqs. 4.11 and 4.12).

#include "fur/image.hpp"

namespace fur {

// The bilateral filter of `values` (1 channel) with a Gaussian of
// `spatial_sigma` pixels and one of `range_sigma` value units, computed on a
// downsampled 3D grid: splat (trilinear), blur (separable Gaussian), slice
// (trilinear). Each pixel is weighted by `weights` (1 channel, same size: the
// object mask), so pixels of weight 0 (the background) do not bleed in.
// `values` may be a crop of a frame whose pixel (0, 0) is the frame's
// (origin_x, origin_y): if the crop holds every pixel of weight above 0, the
// result is the whole frame's, bit for bit, on the crop.
Image bilateral_grid_filter(const Image& values, const Image& weights, float spatial_sigma,
                            float range_sigma, int origin_x = 0, int origin_y = 0);

}  // namespace fur
