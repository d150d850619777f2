// recover_depth: the chain of thesis section 4.2 and the silhouette prior.

#include <algorithm>
#include <cmath>
#include <string>

#include "common/parallel.hpp"
#include "depth/bilateral_grid.hpp"
#include "depth/distance_transform.hpp"
#include "depth/highlights.hpp"
#include "depth/luminance.hpp"
#include "depth/object_box.hpp"
#include "depth/shape_prior.hpp"
#include "depth/shaping.hpp"
#include "depth/sigmoid.hpp"
#include "fur/depth.hpp"
#include "fur/error.hpp"
#include "fur/scale.hpp"

namespace fur {
namespace {

constexpr std::string_view kStage = "recovering depth";

void check_inputs(const Image& rgb, const Image& mask) {
  if (rgb.width < 2 || rgb.height < 2)
    throw Error("the image is " + std::to_string(rgb.width) + "x" + std::to_string(rgb.height) +
                " pixels; Fur needs at least 2x2");
  if (rgb.channels != 3) throw Error("recover_depth needs a 3-channel linear RGB image");
  if (!mask.same_size(rgb) || mask.channels != 1)
    throw Error("the mask is " + std::to_string(mask.width) + "x" + std::to_string(mask.height) +
                " but the image is " + std::to_string(rgb.width) + "x" +
                std::to_string(rgb.height) + "; they must be the same size");
}

// The mask clamped to [0, 1], with anything not finite as 0.
Image clean_mask(const Image& mask) {
  Image out = mask;
  for (float& m : out.pixels) m = std::isfinite(m) ? std::clamp(m, 0.0f, 1.0f) : 0.0f;
  return out;
}

// Eqs. 4.5-4.10: the "dark is deep" depth in [0, 1] over the mask, for the
// pixels of `box` (`mask` is the box's part of the mask). Only the masked
// pixels' depth is used, so the sigmoid and its inverse are evaluated there
// alone; the filter reads the others but gives them no weight.
Image luminance_depth(const Image& rgb, const PixelRect& box, const Image& mask, const DepthSettings& s,
                      const Scale& scale, const Progress& progress) {
  Image lum = luminance(rgb, box);
  remap_highlights(lum, mask, s);
  progress.report(kStage, 0.15);

  const ValueRange range = masked_range(lum, mask);
  // A logarithm of 0 has no value: darker than 1e-4 of the brightest counts as that.
  const float floor = std::max(range.max * 1e-4f, 1e-12f);
  const float sigma = semi_saturation(lum, mask, floor);
  auto for_each_masked = [&](Image& plane, auto&& f) {
    for_each_row(plane.height, [&](int y) {
      for (int x = 0; x < plane.width; ++x)
        if (mask.at(x, y) > 0.0f) plane.at(x, y) = f(plane.at(x, y));
    });
  };
  for_each_masked(lum, [&](float L) { return sigmoid_compress(std::max(L, floor), sigma, s.sigmoid_n); });
  progress.report(kStage, 0.3);

  // The sigmoid's output spans [0, 1]: int_kernel is a fraction of that interval.
  Image d = bilateral_grid_filter(lum, mask, scale.pixels(s.spat_kernel), s.int_kernel, box.x0, box.y0);
  progress.report(kStage, 0.55);

  for_each_masked(d, [&](float v) { return inverse_sigmoid(v, sigma, s.sigmoid_n); });
  // The shaping polynomial works on [0, 1]: the brightest masked point is 1.
  const float top = masked_range(d, mask).max;
  for_each_masked(d, [&](float v) {
    return top > 0.0f ? shape_depth(std::clamp(v / top, 0.0f, 1.0f), s.magic_iterations) : 0.0f;
  });
  progress.report(kStage, 0.7);
  return d;
}

// The luminance depth's fall to 0 at the silhouette, over `width` pixels:
// t (2 - t), a parabola that leaves the silhouette with a finite slope (a
// circle's infinite one would keep a cliff) and meets the inside with slope 0.
float edge_shoulder(float distance, float width) {
  float t = std::clamp(distance / width, 0.0f, 1.0f);
  return t * (2.0f - t);
}

}  // namespace

DepthField recover_depth(const Image& rgb, const Image& raw_mask, const DepthSettings& s,
                         const Progress& progress) {
  check_inputs(rgb, raw_mask);
  Image mask = clean_mask(raw_mask);
  if (max_value(mask) <= 0.0f)
    throw Error("the mask is empty: mark the object white (or select it) and try again");
  progress.report(kStage, 0.0);

  // Distances and kernels are relative to the whole frame, whatever the box.
  const Scale scale = Scale::of_image(rgb.width, rgb.height);
  // One ring of outside pixels around the object: the distance transform
  // then finds every silhouette inside the box, as it would in the frame.
  const PixelRect box = object_box(mask, 1);
  const Image box_mask = crop(mask, box);
  Image lum_depth = luminance_depth(rgb, box, box_mask, s, scale, progress);

  // The silhouette: the prior's inflation and the rounding of the luminance
  // depth at the edge, so that the surface meets the background without a cliff.
  Image distance = distance_to_silhouette(box_mask);
  const float radius = max_value(distance);
  Image prior = inflation_prior(distance, radius);
  const float rounding = std::max(scale.pixels(s.edge_rounding), 1.0f);
  progress.report(kStage, 0.85);

  DepthField field;
  field.depth = Image(rgb.width, rgb.height, 1);
  const float height = s.depth_multiply * radius;
  for_each_row(box.height(), [&](int y) {
    for (int x = 0; x < box.width(); ++x) {
      if (box_mask.at(x, y) <= 0.0f) continue;
      float edge = edge_shoulder(distance.at(x, y), rounding);
      float shape = (1.0f - s.shape_prior) * lum_depth.at(x, y) * edge + s.shape_prior * prior.at(x, y);
      field.depth.at(box.x0 + x, box.y0 + y) = height * shape;
    }
  });
  field.normals = depth_normals(field.depth);
  field.mask = std::move(mask);
  progress.report(kStage, 1.0);
  return field;
}

}  // namespace fur
