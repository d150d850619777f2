#pragma once
// Picks a few lights for each strand point, in proportion to their energy, so
// that shading costs the same whatever the number of lights: lights are
// importance-sampled rather than all traced.

#include <algorithm>
#include <cstdint>
#include <vector>

#include "fur/lights.hpp"

namespace fur {

struct LightChoice {
  std::size_t light;
  float weight;  // 1 / (pdf * samples): makes the sum an unbiased estimate
};

class LightSampler {
 public:
  LightSampler(const LightSet& lights, int samples);

  // How many lights each point evaluates: all of them when there are few.
  int samples() const { return samples_; }
  // The i-th of samples() stratified choices for a point whose random offset
  // is xi in [0, 1). Inline: the shading asks it for every strand point and sample.
  LightChoice choose(int i, float xi) const;

 private:
  std::vector<float> cdf_;  // cumulative energy share of the lights
  // guide_[c]: the first light whose cdf_ exceeds c / guide_.size(), where
  // the search for a u in that cell starts (a few steps, where a binary
  // search over all the lights mispredicted its branches at every step).
  std::vector<std::uint32_t> guide_;
  std::vector<float> weights_;  // per light: 1 / (pdf * samples), 0 for a dark one
  int samples_ = 0;
  bool all_ = false;
};

inline LightChoice LightSampler::choose(int i, float xi) const {
  if (all_) return {static_cast<std::size_t>(i), 1.0f};
  const float u = (i + xi) / samples_;
  // The first light whose cdf_ exceeds u (std::upper_bound's answer), from
  // the guide: back where rounding put u's cell a step too far, then forward.
  const std::size_t cell = std::min(static_cast<std::size_t>(std::max(u, 0.0f) * guide_.size()), guide_.size() - 1);
  std::size_t first = guide_[cell];
  while (first > 0 && cdf_[first - 1] > u) --first;
  while (first < cdf_.size() && cdf_[first] <= u) ++first;
  const std::size_t light = std::min<std::size_t>(first, cdf_.size() - 1);
  return {light, weights_[light]};
}

}  // namespace fur
