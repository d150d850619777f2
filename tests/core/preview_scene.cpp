#include "preview_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "fur/add_fur.hpp"
#include "fur/srgb.hpp"
#include "synthetic_scenes.hpp"

namespace fur::test {

PreviewInputs preview_inputs(int size) {
  Scene scene = render_diffuse(Shape::sphere, size, {-1.0f, -0.5f, 0.6f}, 0.2f);
  PreviewInputs inputs;
  inputs.photo = std::move(scene.rgb);
  inputs.mask = std::move(scene.mask);
  return inputs;
}

Settings preview_settings() { return few_strand_settings(); }

std::vector<std::uint8_t> add_fur_frame(const PreviewInputs& inputs, const Settings& settings,
                                        const Image& background) {
  const FurJob job{.photo = inputs.photo, .mask = inputs.mask, .maps = inputs.maps, .settings = settings,
                   .color_map = inputs.color.empty() ? nullptr : &inputs.color};
  return srgb8(composite_result(job, add_fur(job), background));
}

std::vector<std::uint8_t> srgb8(const Image& linear) {
  const auto byte = [](float unit) {
    return static_cast<std::uint8_t>(std::lround(255.0f * std::clamp(unit, 0.0f, 1.0f)));
  };
  std::vector<std::uint8_t> out;
  for (std::size_t i = 0; i < linear.pixel_count(); ++i) {
    const float* p = &linear.pixels[i * linear.channels];
    for (int c = 0; c < 3; ++c) out.push_back(byte(linear_to_srgb(p[c])));
    out.push_back(linear.channels == 4 ? byte(p[3]) : 255);
  }
  return out;
}

int largest_difference(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  if (a.size() != b.size()) return 255;
  int largest = 0;
  for (std::size_t i = 0; i < a.size(); ++i) largest = std::max(largest, std::abs(int(a[i]) - int(b[i])));
  return largest;
}

}  // namespace fur::test
