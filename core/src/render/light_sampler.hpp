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
  // Per stratum i: its choice is one of the lights first_[i] .. last_[i],
  // those whose share overlaps it. The choice counts the cdf_ steps at or
  // below u among them, a fixed number of compares for each stratum: the
  // search from a guide table that this replaced took a varying number of
  // steps, and its branches mispredicted (a third of choosing and looking
  // up the lights of a point).
  std::vector<std::uint32_t> first_, last_;
  std::vector<float> weights_;  // per light: 1 / (pdf * samples), 0 for a dark one
  int samples_ = 0;
  bool all_ = false;
};

inline LightChoice LightSampler::choose(int i, float xi) const {
  if (all_) return {static_cast<std::size_t>(i), 1.0f};
  const float u = (i + xi) / samples_;
  // The first light whose cdf_ exceeds u (std::upper_bound's answer): cdf_
  // never falls, so it is first_[i] plus the steps from there at or below u.
  std::size_t light = first_[i];
  for (std::size_t j = first_[i]; j < last_[i]; ++j) light += cdf_[j] <= u;
  light = std::min<std::size_t>(light, cdf_.size() - 1);
  return {light, weights_[light]};
}

}  // namespace fur
