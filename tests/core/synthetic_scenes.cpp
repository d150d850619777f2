#include "synthetic_scenes.hpp"

#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>

namespace fur::test {
namespace {

// The squared normalised height of each shape at (u, v) in [-1, 1]^2 (the
// height is radius * sqrt of it); <= 0 means outside.
float shape_height(Shape shape, float u, float v) {
  switch (shape) {
    case Shape::sphere:
      return 1.0f - u * u - v * v;
    case Shape::ellipsoid:  // twice as wide as tall
      return 1.0f - u * u - 4.0f * v * v;
    case Shape::rounded_box: {  // a superellipsoid, flat on top with rounded sides
      float r = std::pow(std::pow(std::abs(u), 4.0f) + std::pow(std::abs(v) * 1.3f, 4.0f), 0.25f);
      return 1.0f - std::pow(r, 4.0f);
    }
  }
  return -1.0f;
}

// Deterministic albedo noise in [-1, 1].
float noise(int x, int y) {
  uint32_t h = static_cast<uint32_t>(x) * 73856093u ^ static_cast<uint32_t>(y) * 19349663u;
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  return (h & 0xffff) / 32767.5f - 1.0f;
}

}  // namespace

Scene render_diffuse(Shape shape, int size, glm::vec3 sun, float texture) {
  Scene s{Image(size, size, 3), Image(size, size, 1), Image(size, size, 1)};
  const float radius = 0.4f * size, centre = 0.5f * size;
  const bool sky_only = glm::length(sun) == 0.0f;
  const glm::vec3 to_sun = sky_only ? glm::vec3(0, 0, 1) : glm::normalize(sun);
  constexpr int kSub = 4;  // 4x4 samples a pixel: an anti-aliased mask
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      float coverage = 0.0f, radiance = 0.0f;
      for (int sy = 0; sy < kSub; ++sy)
        for (int sx = 0; sx < kSub; ++sx) {
          float u = (x + (sx + 0.5f) / kSub - centre) / radius;
          float v = (y + (sy + 0.5f) / kSub - centre) / radius;
          float h2 = shape_height(shape, u, v);
          if (h2 <= 0.0f) continue;
          // Height z = radius * sqrt(h2); its normal from the numerical gradient.
          const float e = 1e-3f;
          float zu = (std::sqrt(std::max(shape_height(shape, u + e, v), 0.0f)) -
                      std::sqrt(std::max(shape_height(shape, u - e, v), 0.0f))) / (2 * e);
          float zv = (std::sqrt(std::max(shape_height(shape, u, v + e), 0.0f)) -
                      std::sqrt(std::max(shape_height(shape, u, v - e), 0.0f))) / (2 * e);
          glm::vec3 n = glm::normalize(glm::vec3(-zu, -zv, 1.0f));
          float sky = 0.5f * (1.0f + n.z);
          float light = sky_only ? sky : 0.9f * std::max(0.0f, glm::dot(n, to_sun)) + 0.1f * sky;
          float albedo = 0.7f * (1.0f + texture * noise(x, y));
          coverage += 1.0f;
          radiance += albedo * light;
        }
      coverage /= kSub * kSub;
      float u = (x + 0.5f - centre) / radius, v = (y + 0.5f - centre) / radius;
      float h2 = shape_height(shape, u, v);
      s.mask.at(x, y) = coverage;
      s.height.at(x, y) = h2 > 0.0f ? radius * std::sqrt(h2) : 0.0f;
      // Background: a mid grey with its own texture, blended at the edge.
      float background = 0.25f + 0.05f * noise(y, x);
      float value = coverage > 0.0f ? radiance / (kSub * kSub) : 0.0f;
      for (int c = 0; c < 3; ++c)
        s.rgb.at(x, y, c) = value + (1.0f - coverage) * background;
    }
  return s;
}

double pearson(const Image& a, const Image& b, const Image& mask) {
  double n = 0, sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    if (mask.pixels[i] <= 0.5f) continue;
    double x = a.pixels[i], y = b.pixels[i];
    n += 1, sa += x, sb += y, saa += x * x, sbb += y * y, sab += x * y;
  }
  double cov = sab - sa * sb / n, va = saa - sa * sa / n, vb = sbb - sb * sb / n;
  return cov / std::sqrt(va * vb);
}

Settings few_strand_settings() {
  Settings s;
  s.grow.hair_density = 20000.0f;
  s.render.samples = 2;
  s.light.light_count = 2;
  s.light.shadowmap_resolution = 256;
  return s;
}

}  // namespace fur::test
