#include "render/light_sampler.hpp"

#include <algorithm>

#include "depth/luminance.hpp"

namespace fur {
namespace {

float energy(const DirectionalLight& light) {
  return rec709_luminance(light.color.r, light.color.g, light.color.b);
}

}  // namespace

LightSampler::LightSampler(const LightSet& lights, int samples) {
  const std::size_t n = lights.lights.size();
  all_ = n <= static_cast<std::size_t>(samples);
  samples_ = all_ ? static_cast<int>(n) : samples;
  float total = 0.0f;
  for (const DirectionalLight& l : lights.lights) {
    total += std::max(energy(l), 0.0f);
    cdf_.push_back(total);
  }
  if (total <= 0.0f) {  // all black: nothing to choose, nothing to add
    samples_ = all_ ? samples_ : 0;
    return;
  }
  for (float& c : cdf_) c /= total;
  for (std::size_t light = 0; light < n; ++light) {
    const float pdf = cdf_[light] - (light > 0 ? cdf_[light - 1] : 0.0f);
    weights_.push_back(pdf > 0.0f ? 1.0f / (pdf * samples_) : 0.0f);
  }
  // Stratum i's u = (i + xi) / samples for xi in [0, 1) lies between these
  // two (rounding can take i + xi up to i + 1), and upper_bound never falls.
  const auto upper_bound_at = [&](float u) {
    return static_cast<std::uint32_t>(std::upper_bound(cdf_.begin(), cdf_.end(), u) - cdf_.begin());
  };
  for (int i = 0; i < samples_; ++i) {
    first_.push_back(upper_bound_at((i + 0.0f) / samples_));
    last_.push_back(upper_bound_at((i + 1.0f) / samples_));
  }
}

}  // namespace fur
