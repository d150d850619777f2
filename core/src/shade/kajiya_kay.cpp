#include "shade/kajiya_kay.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "shade/unit_vector.hpp"

namespace fur {

namespace {

// x^n for a whole n >= 1, by squaring: at most 2 log2(n) multiplications.
float whole_power(float x, int n) {
  float result = n & 1 ? x : 1.0f;
  while (n >>= 1) {
    x *= x;
    if (n & 1) result *= x;
  }
  return result;
}

// The largest half power taken by squaring (six squarings).
constexpr float kMaxWholeHalfPower = 64.0f;

// sin(t, x)^power for unit t and x, written as (1 - (t.x)^2)^(power/2) as in 4.22.
// Rounding can take 1 - (t.x)^2 a hair below 0 when t is parallel to x, and a
// negative base to a fractional power is NaN; clamping gives the true value, 0.
// Where power/2 is a whole number (the default diffuse power, 10, makes it 5)
// by multiplications; otherwise as exp2 of a logarithm, flushed to 0 where the
// result would be denormal: the renderer calls this twice per strand point
// and light, and std::pow's underflow path (a high specular power far from
// the highlight) costs ten times its usual time.
float sine_power(const glm::vec3& t, const glm::vec3& x, float power) {
  if (power == 0.0f) return 1.0f;
  const float cosine = glm::dot(t, x);
  const float sine_squared = std::max(0.0f, 1.0f - cosine * cosine);
  if (sine_squared <= 0.0f) return 0.0f;
  const float half = 0.5f * power;
  // log2 x <= (x - 1) / ln 2: where even that bound puts the exponent below
  // the flush to 0 (with a step to spare for log2's rounding), the result is 0
  // without the logarithm. A high specular power is 0 for most lights.
  if (half * (sine_squared - 1.0f) * std::numbers::log2e_v<float> < -127.0f) return 0.0f;
  if (half >= 1.0f && half <= kMaxWholeHalfPower && half == std::floor(half)) {
    // The powers on the way are greater than the result, so only it can be denormal.
    const float result = whole_power(sine_squared, static_cast<int>(half));
    return result < std::numeric_limits<float>::min() ? 0.0f : result;
  }
  const float exponent = half * std::log2(sine_squared);
  return exponent < -126.0f ? 0.0f : std::exp2(exponent);
}

// A rougher strand (roughness_scale > 1) has a wider highlight: the
// highlight's width goes as 1 / sqrt(P_s), so its power is P_s / roughness_scale^2.
float highlight_power(float specular_power, float roughness_scale) {
  const float roughness = roughness_scale > 0.0f ? roughness_scale : 1.0f;
  return roughness == 1.0f ? specular_power : specular_power / (roughness * roughness);
}

}  // namespace

KajiyaKay::KajiyaKay(float diffuse_power, const glm::vec3& specular_color, float specular_power)
    : diffuse_power_(diffuse_power),
      specular_color_(specular_color),
      specular_power_(specular_power) {}

KajiyaKay::KajiyaKay(const ShadeSettings& s)
    : KajiyaKay(s.fur_diffuse_power,
                {s.fur_specular_r, s.fur_specular_g, s.fur_specular_b},
                s.fur_specular_power) {}

float KajiyaKay::diffuse_term(const glm::vec3& tangent, const glm::vec3& to_light) const {
  return sine_power(tangent, to_light, diffuse_power_);
}

// The thesis prints this term of 4.22 as (1 - (t.h))^(P_s/2). Banks's form, and
// the derivation the diffuse term shares (sin^2 of the angle between t and h is
// 1 - (t.h)^2), square t.h; unsquared, the term would not be symmetric in the
// tangent's sign, and strands pointing the other way would shade differently.
float KajiyaKay::specular_term(const glm::vec3& tangent, const glm::vec3& half_vector) const {
  return sine_power(tangent, half_vector, specular_power_);
}

// 4.22 as printed, without a term for which side of the strand the light is on:
// Kajiya-Kay integrates over the whole cylinder and has none. Shadowing by the
// strand itself and by the fur in front of it is the renderer's shadow maps' job.
glm::vec3 KajiyaKay::reflect(const glm::vec3& t, const glm::vec3& l, const std::optional<glm::vec3>& e,
                             const glm::vec3& diffuse_color, float specular_power) const {
  glm::vec3 psi = diffuse_color * diffuse_term(t, l);
  // An eye of zero length leaves h = l. An eye exactly opposite the light leaves
  // no half vector at all; that is light passing straight through, which this
  // model does not describe, so there is no highlight.
  if (const auto h = unit_vector(l + e.value_or(glm::vec3(0.0f))))
    psi += glm::max(specular_color_, glm::vec3(0.0f)) * sine_power(t, *h, specular_power);
  return psi;
}

glm::vec3 KajiyaKay::shade(const HairGeometry& geometry, const glm::vec3& to_light,
                           const glm::vec3& base_color) const {
  // Without a tangent or a light direction there is no reflection to speak of.
  const auto t = unit_vector(geometry.tangent);
  const auto l = unit_vector(to_light);
  if (!t || !l) return glm::vec3(0.0f);
  return reflect(*t, *l, unit_vector(geometry.to_eye), glm::max(base_color, glm::vec3(0.0f)),
                 highlight_power(specular_power_, geometry.roughness_scale));
}

void KajiyaKay::shade_lights(const HairGeometry& geometry, const glm::vec3& base_color,
                             std::span<const LightArrival> lights, std::span<glm::vec3> scales) const {
  const auto t = unit_vector(geometry.tangent);
  const auto e = unit_vector(geometry.to_eye);
  const glm::vec3 diffuse_color = glm::max(base_color, glm::vec3(0.0f));
  const float power = highlight_power(specular_power_, geometry.roughness_scale);
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const auto l = unit_vector(lights[i].to_light);
    scales[i] = t && l ? lights[i].transmittance * reflect(*t, *l, e, diffuse_color, power) : glm::vec3(0.0f);
  }
}

}  // namespace fur
