// object_reflectance: shading, bright spots, light colour (fur/reflectance.hpp).

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>

#include "albedo/bright_spots.hpp"
#include "albedo/push_pull.hpp"
#include "albedo/weighted_blur.hpp"
#include "common/parallel.hpp"
#include "depth/distance_transform.hpp"
#include "depth/highlights.hpp"
#include "depth/luminance.hpp"
#include "depth/shape_prior.hpp"
#include "fur/error.hpp"
#include "fur/reflectance.hpp"
#include "fur/scale.hpp"

namespace fur {
namespace {

// Where eq. 4.6 starts: l_hmax, or the histogram's own start when auto. The
// depth stage's enhancement (4.5) has no start of its own; the highlights are
// then found as with auto.
float highlight_start(const Image& lum, const Image& mask, const DepthSettings& s) {
  const ValueRange range = masked_range(lum, mask);
  if (s.highlight_start_is_auto() || s.l_enhance) return find_highlight_start(lum, mask, range);
  return range.min + s.l_hmax * (range.max - range.min);
}

// The mask where it counts for the shading: the object without its spots.
Image weights_without(const Image& mask, const Image* spots) {
  Image w = mask;
  if (spots)
    for (std::size_t i = 0; i < w.pixels.size(); ++i) w.pixels[i] *= 1.0f - spots->pixels[i];
  return w;
}

// Log luminance over its large-scale mean (step 1) and the bright spots it
// shows (step 2), found twice so that the spots do not lift the shading.
struct Split {
  Image log_shading;  // log S
  Image spots;        // 1 on highlights and reflections
};

Split split_shading(const Image& lum, const Image& mask, float start, float sigma, int margin) {
  const ValueRange range = masked_range(lum, mask);
  const float floor = std::max(range.max * 1e-4f, 1e-12f);  // a logarithm of 0 has no value
  Image log_lum(lum.width, lum.height, 1);
  for (std::size_t i = 0; i < lum.pixels.size(); ++i) log_lum.pixels[i] = std::log(std::max(lum.pixels[i], floor));

  Image weights = mask;
  for (std::size_t i = 0; i < weights.pixels.size(); ++i)
    if (lum.pixels[i] > start) weights.pixels[i] = 0.0f;
  Split split;
  for (int pass = 0; pass < 2; ++pass) {
    split.log_shading = weighted_blur(log_lum, weights, sigma, std::log(floor));
    Image excess = log_lum;
    for (std::size_t i = 0; i < excess.pixels.size(); ++i) excess.pixels[i] -= split.log_shading.pixels[i];
    split.spots = find_bright_spots(excess, lum, mask, start, margin);
    weights = weights_without(mask, &split.spots);
  }
  return split;
}

// The weighted mean of a plane.
float weighted_mean(const Image& plane, const Image& weights) {
  double sum = 0.0, weight = 0.0;
  for (std::size_t i = 0; i < plane.pixels.size(); ++i) {
    sum += double(weights.pixels[i]) * plane.pixels[i];
    weight += weights.pixels[i];
  }
  return weight > 0.0 ? static_cast<float>(sum / weight) : 0.0f;
}

}  // namespace

glm::vec3 illuminant_color(const LightSet& lights) {
  glm::vec3 sum(0.0f);
  for (const DirectionalLight& light : lights.lights) sum += light.color;
  const float strongest = std::max({sum.r, sum.g, sum.b});
  if (!(strongest > 0.0f) || !std::isfinite(strongest)) return glm::vec3(1.0f);
  sum = glm::max(sum, glm::vec3(strongest / 50.0f));
  return sum / rec709_luminance(sum.r, sum.g, sum.b);
}

Reflectance object_reflectance(const Image& photo, const Image& raw_mask, const LightSet& lights,
                               const DepthSettings& depth) {
  if (photo.channels != 3 || raw_mask.channels != 1 || !photo.same_size(raw_mask))
    throw Error("object reflectance: the photo must be RGB and the mask grey, of one size");
  Image mask = raw_mask;
  for (float& m : mask.pixels) m = std::isfinite(m) ? std::clamp(m, 0.0f, 1.0f) : 0.0f;
  const Image lum = luminance(photo);

  const Scale scale = Scale::of_image(photo.width, photo.height);
  const float sigma = std::max(2.0f, 0.25f * max_value(distance_to_silhouette(mask)));
  const int margin = std::max(2, static_cast<int>(std::lround(0.003f * scale.shorter_edge)));
  const Split split = split_shading(lum, mask, highlight_start(lum, mask, depth), sigma, margin);

  const float log_mean = weighted_mean(split.log_shading, weights_without(mask, &split.spots));
  const glm::vec3 light = illuminant_color(lights);
  Image reflectance(photo.width, photo.height, 3);
  for_each_row(photo.height, [&](int y) {
    for (int x = 0; x < photo.width; ++x) {
      const float unshade = std::exp(log_mean - split.log_shading.at(x, y));
      glm::vec3 c(0.0f);
      for (int k = 0; k < 3; ++k) {
        const float v = photo.at(x, y, k) * unshade / light[k];
        c[k] = std::isfinite(v) && v > 0.0f ? v : 0.0f;
      }
      const float top = std::max({c.r, c.g, c.b});
      if (top > 1.0f) c /= top;
      for (int k = 0; k < 3; ++k) reflectance.at(x, y, k) = c[k];
    }
  });
  // The silhouette's anti-aliased pixels mix in the background: they are
  // filled from the inside too, the more the less they cover.
  Image known = weights_without(mask, &split.spots);
  for (float& w : known.pixels) w = std::clamp(2.0f * w - 1.0f, 0.0f, 1.0f);
  return {push_pull_fill(std::move(reflectance), std::move(known)), split.spots};
}

Image without_bright_spots(const Image& image, const Image& bright_spots) {
  if (max_value(bright_spots) <= 0.0f) return image;
  Image known = bright_spots;
  for (float& w : known.pixels) w = 1.0f - w;
  return push_pull_fill(image, std::move(known));
}

}  // namespace fur
