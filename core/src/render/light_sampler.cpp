#include "render/light_sampler.hpp"

#include <algorithm>

#include "depth/luminance.hpp"

namespace fur {
namespace {

// Guide cells a light: about one light a cell, so that a search takes a step or two.
constexpr std::size_t kGuideCellsPerLight = 2;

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
  guide_.resize(kGuideCellsPerLight * n);
  for (std::size_t c = 0; c < guide_.size(); ++c)
    guide_[c] = static_cast<std::uint32_t>(
        std::upper_bound(cdf_.begin(), cdf_.end(), static_cast<float>(c) / guide_.size()) - cdf_.begin());
}

}  // namespace fur
