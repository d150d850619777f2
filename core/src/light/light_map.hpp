#pragma once
// What the importance sampling (median_cut.hpp) samples: a picture of the light
// around the object in which every pixel is a direction with a weight. There are
// two: the photo on the hemisphere toward the camera (hemisphere_map.hpp, thesis
// eqs. 4.38, 4.39) and an equirectangular light probe (probe_map.hpp).
//
// The sampling works in pixel space only; what a map adds is where its pixels
// are, what each weighs and which direction each one is.

#include <cmath>

#include <glm/vec3.hpp>

#include "common/pixel_rect.hpp"
#include "fur/image.hpp"

namespace fur {

// The pixels [x_begin, x_end) of one row that belong to the map, and the weight
// each of them carries: the factor that turns its radiance into its share of
// the irradiance (see each map for why it is what it is).
struct MapRow {
  int x_begin = 0, x_end = 0;
  double pixel_weight = 0.0;
};

class LightMap {
 public:
  virtual ~LightMap() = default;

  // Linear RGB radiance; 1 channel is read as grey.
  virtual const Image& radiance() const = 0;
  // The bounding rectangle of the map's pixels; rows and columns outside it are never read.
  virtual PixelRect domain() const = 0;
  virtual MapRow row(int y) const = 0;
  // A pixel's width over its height, both as angles: how a region's longer side
  // is decided. 1 for the photo (split in plain pixels), smaller toward the
  // poles of a probe, whose rows shrink there.
  virtual double pixel_aspect(int y) const = 0;
  // Unit directions, from the lit point toward the light, of the pixels
  // [x_begin, x_end) of row y.
  virtual void directions(int y, int x_begin, int x_end, glm::dvec3* out) const = 0;
};

// A pixel's linear RGB with negative and non-finite channels read as 0, so that
// a stray NaN or a negative value left by a filter neither poisons the sums nor
// takes light away.
inline glm::dvec3 pixel_radiance(const Image& image, int x, int y) {
  auto clean = [](float v) { return std::isfinite(v) && v > 0.0f ? double(v) : 0.0; };
  if (image.channels < 3) {
    double grey = clean(image.at(x, y, 0));
    return {grey, grey, grey};
  }
  return {clean(image.at(x, y, 0)), clean(image.at(x, y, 1)), clean(image.at(x, y, 2))};
}

// Rec. 709 luminance of linear RGB: the energy the sampling balances.
inline double rec709_luminance(const glm::dvec3& rgb) {
  return 0.2126 * rgb.r + 0.7152 * rgb.g + 0.0722 * rgb.b;
}

// The weighted mean and the largest luminance over the map's pixels: what the
// `magnitude` rule for the number of lights reads.
struct LuminanceStats {
  double mean = 0.0;
  double max = 0.0;
};
LuminanceStats luminance_stats(const LightMap& map);

}  // namespace fur
