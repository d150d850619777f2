#pragma once
// The render issue's scenes, shared by the benchmarks that time them: a
// photo-like input and the standard look.

#include <algorithm>
#include <cmath>

#include "fur/image.hpp"
#include "fur/settings.hpp"

namespace fur::bench {

// The object's share of the frame in the standard scene: an ellipse with
// radii 0.42 and 0.38 of the frame's side.
inline constexpr float kStandardObjectShare = 3.14159265f * 0.42f * 0.38f;

// A textured, side-lit ellipsoid on a textured background, width x height,
// covering `object_share` of the frame (its radii in the ratio 0.42 : 0.38).
inline void photo_like(int width, int height, float object_share, Image& rgb, Image& mask) {
  rgb = Image(width, height, 3);
  mask = Image(width, height, 1);
  const float shorter = static_cast<float>(std::min(width, height));
  const float k = std::sqrt(object_share * width * height / (kStandardObjectShare * shorter * shorter));
  const float rx = 0.42f * k * shorter, ry = 0.38f * k * shorter;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const float u = (x + 0.5f - 0.5f * width) / rx, v = (y + 0.5f - 0.5f * height) / ry;
      const float r2 = u * u + v * v, noise = 0.05f * std::sin(x * 0.7f) * std::cos(y * 0.9f);
      const bool inside = r2 < 1.0f;
      const float z = inside ? std::sqrt(1.0f - r2) : 0.0f;
      const float lit = 0.15f + 0.85f * std::max(0.0f, -0.6f * u - 0.3f * v + 0.7f * z);
      const float sky = y < height / 2 ? 0.9f : 0.3f;  // a bright sky above, darker ground
      for (int c = 0; c < 3; ++c)
        rgb.at(x, y, c) = inside ? (0.55f + noise) * lit * (1.0f - 0.15f * c) : sky * (0.8f + 0.1f * c) + noise;
      mask.at(x, y) = inside ? 1.0f : 0.0f;
    }
}

// The square standard input, the object covering about half of it.
inline void photo_like(int size, Image& rgb, Image& mask) { photo_like(size, size, kStandardObjectShare, rgb, mask); }

// The standard scene's settings: 64 lights from the image plus a test light.
inline Settings standard_settings(LightingModel lighting_model = LightingModel::KajiyaKay) {
  Settings settings;
  settings.shade.lighting_model = lighting_model;
  // hair_density is per unit area (shorter edge = 1): 500,000 strands on the
  // ellipsoid's ~0.5 of the frame (the view-normal factor thins the rim).
  settings.grow.hair_density = 1.1e6f;
  settings.render.samples = 16;
  settings.light.light_count = 64;
  settings.light.test_light = true;
  settings.light.test_light_x = 0.5f, settings.light.test_light_y = 0.5f, settings.light.test_light_z = -1.0f;
  return settings;
}

// The preview scene's size: the dialog's preview of the standard scene.
inline constexpr int kPreviewSize = 512;

}  // namespace fur::bench
