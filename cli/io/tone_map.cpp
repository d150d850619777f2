// Tone mapping of HDR photos for the composite's background: the global
// operator of Reinhard and Devlin 2005 ("Dynamic range reduction inspired by
// photoreceptor physiology"), with full light adaptation and none to colour,
// the settings GEGL's reinhard05 has by default (the thesis used "a simple
// global tonemapping operator" for the same purpose). Our own rather than
// GEGL's: that one reads the luminance through a babl conversion that babl
// picks by timing, so the background changed by a step here and there from
// run to run; this one gives the same bytes every time, on all the workers.

#include <algorithm>
#include <cmath>
#include <vector>

#include <tbb/parallel_for.h>

#include "fur/luminance.hpp"
#include "image_io.hpp"

namespace fur::cli {
namespace {

// Keeps the logarithm of black finite (the constant GEGL's operator uses).
constexpr float kLogFloor = 2.3e-5f;

// The statistics of the luminance the operator adapts to.
struct LuminanceStats {
  float min = INFINITY, max = 0.0f;
  double log_sum = 0.0;  // of log(kLogFloor + Y)
};

// Per row, then the rows in order: the same sums whatever the threads.
LuminanceStats luminance_stats(const Image& luminance) {
  std::vector<LuminanceStats> rows(luminance.height);
  tbb::parallel_for(0, luminance.height, [&](int y) {
    LuminanceStats& row = rows[y];
    for (int x = 0; x < luminance.width; ++x) {
      const float v = luminance.at(x, y);
      row.min = std::min(row.min, v), row.max = std::max(row.max, v);
      row.log_sum += std::log(kLogFloor + v);
    }
  });
  LuminanceStats all;
  for (const LuminanceStats& row : rows)
    all.min = std::min(all.min, row.min), all.max = std::max(all.max, row.max), all.log_sum += row.log_sum;
  return all;
}

// Reinhard and Devlin's contrast m = 0.3 + 0.7 k^1.4 from the key k of the
// image: how far its log-average luminance lies from its brightest (0)
// toward its darkest (1) end, in logarithms.
float contrast_of(const LuminanceStats& stats, std::size_t pixels) {
  const float log_max = std::log(stats.max), log_min = std::log(kLogFloor + stats.min);
  const float log_average = static_cast<float>(stats.log_sum / static_cast<double>(pixels));
  float key = (log_max - log_average) / (log_max - log_min);
  key = std::isfinite(key) ? std::clamp(key, 0.0f, 1.0f) : 1.0f;  // a flat image has no key
  return 0.3f + 0.7f * std::pow(key, 1.4f);
}

}  // namespace

fur::Image tone_map(const fur::Image& hdr) {
  fur::Image luminance(hdr.width, hdr.height, 1);
  fur::Image out(hdr.width, hdr.height, 3);
  tbb::parallel_for(0, hdr.height, [&](int y) {
    for (int x = 0; x < hdr.width; ++x) {
      for (int c = 0; c < 3; ++c) out.at(x, y, c) = hdr.at(x, y, c) > 0.0f ? hdr.at(x, y, c) : 0.0f;  // NaN too
      luminance.at(x, y) = rec709_luminance(out.at(x, y, 0), out.at(x, y, 1), out.at(x, y, 2));
    }
  });
  const LuminanceStats stats = luminance_stats(luminance);
  if (!(stats.max > 0.0f)) return out;  // black stays black
  const float m = contrast_of(stats, hdr.pixel_count());

  // Each channel by the photoreceptor response c / (c + Y^m), adapted to the
  // pixel's own luminance Y; then the responses of the lit pixels stretched
  // to fill [0, 1].
  std::vector<float> row_min(hdr.height, INFINITY), row_max(hdr.height, -INFINITY);
  tbb::parallel_for(0, hdr.height, [&](int y) {
    for (int x = 0; x < hdr.width; ++x) {
      const float l = luminance.at(x, y);
      if (l == 0.0f) continue;
      const float semi_saturation = std::pow(l, m);
      for (int c = 0; c < 3; ++c) {
        float& v = out.at(x, y, c);
        v /= v + semi_saturation;
        row_min[y] = std::min(row_min[y], v), row_max[y] = std::max(row_max[y], v);
      }
    }
  });
  const float lo = *std::min_element(row_min.begin(), row_min.end());
  const float range = *std::max_element(row_max.begin(), row_max.end()) - lo;
  if (!(range > 0.0f)) return out;
  tbb::parallel_for(0, hdr.height, [&](int y) {
    for (int x = 0; x < hdr.width; ++x)
      for (int c = 0; c < 3; ++c) out.at(x, y, c) = std::clamp((out.at(x, y, c) - lo) / range, 0.0f, 1.0f);
  });
  return out;
}

}  // namespace fur::cli
