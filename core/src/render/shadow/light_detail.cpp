#include "render/shadow/light_detail.hpp"

#include <algorithm>
#include <cstddef>
#include <numeric>

#include "fur/luminance.hpp"

namespace fur::shadow {
namespace {

double energy(const DirectionalLight& light) {
  return std::max(0.0, double(rec709_luminance(light.color.r, light.color.g, light.color.b)));
}

}  // namespace

std::vector<std::uint8_t> full_detail_lights(const std::vector<DirectionalLight>& lights) {
  double total = 0.0;
  for (const DirectionalLight& light : lights) total += energy(light);
  if (!(total > 0.0)) return std::vector<std::uint8_t>(lights.size(), 1);
  std::vector<std::size_t> order(lights.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return energy(lights[a]) > energy(lights[b]); });
  std::vector<std::uint8_t> full(lights.size(), 0);
  double carried = 0.0;
  for (std::size_t l : order) {
    if (carried >= kFullDetailShare * total || energy(lights[l]) < kMinFullDetailShare * total) break;
    full[l] = 1;
    carried += energy(lights[l]);
  }
  return full;
}

}  // namespace fur::shadow
