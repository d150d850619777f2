#pragma once
// Kajiya and Kay's hair model in Banks's form (thesis section 4.4.1, eq. 4.22).

#include <optional>
#include <span>

#include <glm/vec3.hpp>

#include "fur/settings.hpp"
#include "shade/hair_model.hpp"

namespace fur {

// psi = K_d (1 - (t.l)^2)^(P_d/2) + K_s (1 - (t.h)^2)^(P_s/2)          (4.22)
//
// with t the tangent, l the direction to the light, h the half vector of l and
// the direction to the eye; K_d the strand's base colour, P_d fur_diffuse_power,
// K_s fur_specular_r/g/b and P_s fur_specular_power. Both terms are powers of a
// sine: 1 - (t.x)^2 = sin^2(t, x).
//
// Normalisation: with P_d = 1, K_d = 1 and the light perpendicular to the strand
// the diffuse term is 1, so the fur_diffuse colour a user sets is the strand's
// colour under a light at right angles to it, as with a Lambertian surface lit
// head-on. Higher P_d narrows the lit band around that angle without raising it.
// A strand's roughness_scale (per-strand variation) divides P_s by its square.
class KajiyaKay : public HairModel {
 public:
  KajiyaKay(float diffuse_power, const glm::vec3& specular_color, float specular_power);
  explicit KajiyaKay(const ShadeSettings& settings);

  glm::vec3 shade(const HairGeometry& geometry, const glm::vec3& to_light,
                  const glm::vec3& base_color) const override;

  // shade_in_fur for each light, the point's own part (its tangent, the eye,
  // the strand's highlight power and colour) worked out once: the same values.
  void shade_lights(const HairGeometry& geometry, const glm::vec3& base_color, std::span<const LightArrival> lights,
                    std::span<glm::vec3> scales) const override;

  // The two terms of 4.22 without their colours, for unit vectors.
  float diffuse_term(const glm::vec3& tangent, const glm::vec3& to_light) const;
  float specular_term(const glm::vec3& tangent, const glm::vec3& half_vector) const;

 private:
  // 4.22 for unit t and l, the eye e (if it has a direction) and the
  // strand's highlight power.
  glm::vec3 reflect(const glm::vec3& t, const glm::vec3& l, const std::optional<glm::vec3>& e,
                    const glm::vec3& diffuse_color, float specular_power) const;

  float diffuse_power_;      // P_d
  glm::vec3 specular_color_; // K_s
  float specular_power_;     // P_s
};

}  // namespace fur
