// LightSampler: which light each stratified choice takes, and its weight.

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "common/random.hpp"
#include "fur/luminance.hpp"
#include "render/light_sampler.hpp"

namespace fur {
namespace {

LightSet grey_lights(const std::vector<float>& energies) {
  LightSet set;
  for (float e : energies) set.lights.push_back({glm::vec3(0, 0, 1), glm::vec3(e)});
  return set;
}

// Energies 1, 2, 3 and 4 (shares 0.1, 0.2, 0.3, 0.4), two choices a point:
// choice i takes u = (i + xi) / 2 and the light whose share holds u.
TEST(LightSampler, ChoosesTheLightWhoseShareHoldsTheStratum) {
  const LightSampler sampler(grey_lights({1, 2, 3, 4}), 2);
  ASSERT_EQ(sampler.samples(), 2);
  struct Case {
    int i;
    float xi;
    std::size_t light;
    float share;
  };
  for (const Case& c : {Case{0, 0.1f, 0, 0.1f}, Case{0, 0.5f, 1, 0.2f}, Case{0, 0.7f, 2, 0.3f},
                        Case{1, 0.1f, 2, 0.3f}, Case{1, 0.5f, 3, 0.4f}, Case{1, 0.99f, 3, 0.4f}}) {
    const LightChoice choice = sampler.choose(c.i, c.xi);
    EXPECT_EQ(choice.light, c.light) << "choice " << c.i << " at " << c.xi;
    EXPECT_NEAR(choice.weight, 1.0f / (c.share * 2), 1e-4f) << "choice " << c.i << " at " << c.xi;
  }
}

// Lights with no energy are never chosen, wherever u falls.
TEST(LightSampler, NeverChoosesADarkLight) {
  const LightSampler sampler(grey_lights({0, 1, 0, 0, 3, 0}), 4);
  for (int i = 0; i < 4; ++i)
    for (float xi = 0.0f; xi < 1.0f; xi += 1.0f / 64) {
      const std::size_t light = sampler.choose(i, xi).light;
      EXPECT_TRUE(light == 1 || light == 4) << "choice " << i << " at " << xi << " took light " << light;
    }
}

// The count within a stratum's lights finds what a binary search over the
// cumulative shares finds, for 65 lights of random energies (some dark) at
// random u and at both ends of every stratum (xi = 0, and the float just
// below 1, with which i + xi rounds up to i + 1 for i >= 1).
TEST(LightSampler, StratumSearchMatchesABinarySearch) {
  std::vector<float> energies;
  Random random(1, 2, 3);
  for (int l = 0; l < 65; ++l) energies.push_back(l % 7 == 3 ? 0.0f : 10.0f * random.uniform() * random.uniform());
  const LightSampler sampler(grey_lights(energies), 8);
  std::vector<float> cdf;
  float total = 0.0f;
  for (float e : energies) cdf.push_back(total += rec709_luminance(e, e, e));  // as the sampler weighs a light
  for (float& c : cdf) c /= total;
  for (int n = 0; n < 20000; ++n) {
    const int i = n % 8;
    const float xi = n < 8 ? 0.0f : n < 16 ? 0x1.fffffep-1f : random.uniform();
    const float u = (i + xi) / 8;
    const std::size_t expected =
        std::min<std::size_t>(std::upper_bound(cdf.begin(), cdf.end(), u) - cdf.begin(), cdf.size() - 1);
    ASSERT_EQ(sampler.choose(i, xi).light, expected) << "u = " << u;
  }
}

}  // namespace
}  // namespace fur
