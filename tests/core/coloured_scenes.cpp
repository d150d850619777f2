#include "coloured_scenes.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "fur/luminance.hpp"

namespace fur::test {
namespace {

glm::vec3 pixel(const Image& image, std::size_t i) {
  return {image.pixels[i * image.channels], image.pixels[i * image.channels + 1],
          image.pixels[i * image.channels + 2]};
}

// CIELAB of a linear Rec. 709 colour (D65 white).
glm::dvec3 lab(glm::vec3 rgb) {
  const double X = 0.4124 * rgb.r + 0.3576 * rgb.g + 0.1805 * rgb.b;
  const double Y = 0.2126 * rgb.r + 0.7152 * rgb.g + 0.0722 * rgb.b;
  const double Z = 0.0193 * rgb.r + 0.1192 * rgb.g + 0.9505 * rgb.b;
  const auto f = [](double t) { return t > 216.0 / 24389.0 ? std::cbrt(t) : (24389.0 / 27.0 * t + 16.0) / 116.0; };
  const double fx = f(X / 0.95047), fy = f(Y), fz = f(Z / 1.08883);
  return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

}  // namespace

float luminance(glm::vec3 c) { return rec709_luminance(c.r, c.g, c.b); }

Photo lit_sphere(int width, int height, glm::vec3 light, const Albedo& albedo) {
  Photo p{Image(width, height, 3), Image(width, height, 1)};
  const float radius = 0.35f * std::min(width, height);
  const glm::vec2 centre(0.5f * width, 0.5f * height);
  const glm::vec3 to_light = glm::normalize(glm::vec3(-0.5f, -0.6f, 0.7f));
  constexpr int kSub = 4;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      float coverage = 0.0f, shade = 0.0f;
      for (int sy = 0; sy < kSub; ++sy)
        for (int sx = 0; sx < kSub; ++sx) {
          const glm::vec2 d = (glm::vec2(x + (sx + 0.5f) / kSub, y + (sy + 0.5f) / kSub) - centre) / radius;
          const float h2 = 1.0f - glm::dot(d, d);
          if (h2 <= 0.0f) continue;
          const glm::vec3 n(d.x, d.y, std::sqrt(h2));
          coverage += 1.0f;
          shade += 0.1f + 0.9f * std::max(0.0f, glm::dot(n, to_light));
        }
      coverage /= kSub * kSub;
      shade = coverage > 0.0f ? shade / (kSub * kSub * coverage) : 0.0f;
      const glm::vec3 object = albedo(x, y) * light * shade;
      const glm::vec3 ground = 0.5f * light * 0.55f;
      const glm::vec3 c = glm::clamp(coverage * object + (1.0f - coverage) * ground, 0.0f, 1.0f);
      for (int k = 0; k < 3; ++k) p.rgb.at(x, y, k) = c[k];
      p.mask.at(x, y) = coverage;
    }
  return p;
}

Photo lit_sphere(int width, int height, glm::vec3 light, glm::vec3 albedo) {
  return lit_sphere(width, height, light, [albedo](int, int) { return albedo; });
}

void paint_reflection(Photo& photo, int x0, int y0, int width, int height, glm::vec3 radiance) {
  for (int y = y0; y < y0 + height; ++y)
    for (int x = x0; x < x0 + width; ++x)
      if (photo.mask.at(x, y) >= 1.0f)
        for (int k = 0; k < 3; ++k) photo.rgb.at(x, y, k) = std::min(radiance[k], 1.0f);
}

glm::vec3 mean_color(const Image& rgb, const Image& mask, const Image* alpha) {
  glm::dvec3 sum(0.0);
  double weight = 0.0;
  for (std::size_t i = 0; i < mask.pixel_count(); ++i) {
    const double w = double(mask.pixels[i]) * (alpha ? alpha->pixels[i * alpha->channels + alpha->channels - 1] : 1.0f);
    sum += w * glm::dvec3(pixel(rgb, i));
    weight += w;
  }
  return weight > 0.0 ? glm::vec3(sum / weight) : glm::vec3(0.0f);
}

double delta_e_at_equal_luminance(glm::vec3 a, glm::vec3 b) {
  const float la = luminance(a), lb = luminance(b);
  if (lb > 0.0f) b *= la / lb;
  return glm::length(lab(a) - lab(b));
}

double highlight_log_contrast(const Image& image, const Image& reference, const Image& mask) {
  const int w = mask.width, h = mask.height;
  std::vector<float> object;
  for (std::size_t i = 0; i < mask.pixel_count(); ++i)
    if (mask.pixels[i] >= 0.5f) object.push_back(luminance(pixel(reference, i)));
  std::sort(object.begin(), object.end());
  const float threshold = object[object.size() - std::max<std::size_t>(1, object.size() * 3 / 100)];
  std::vector<glm::ivec2> bright;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (mask.at(x, y) >= 0.5f && luminance(pixel(reference, mask.index(x, y))) >= threshold) bright.push_back({x, y});
  double top = 0.0, ring = 0.0;
  int tops = 0, rings = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (mask.at(x, y) < 0.5f) continue;
      float nearest = 1e9f;
      for (const glm::ivec2& b : bright) nearest = std::min(nearest, glm::length(glm::vec2(b - glm::ivec2(x, y))));
      const float l = luminance(pixel(image, mask.index(x, y)));
      if (nearest == 0.0f) top += l, ++tops;
      else if (nearest >= 6.0f && nearest <= 16.0f) ring += l, ++rings;
    }
  return std::log((top / tops) / (ring / rings));
}

}  // namespace fur::test
