// The Kajiya-Kay hair model (eq. 4.22), the model factory and the underlying
// surface's plastic shader against values worked out by hand.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "fur/error.hpp"
#include "shade/hair_color.hpp"
#include "shade/hair_model.hpp"
#include "shade/kajiya_kay.hpp"
#include "shade/marschner_model.hpp"
#include "shade/physical_hair_model.hpp"
#include "shade/plastic.hpp"

namespace fur {
namespace {

const glm::vec3 kX(1, 0, 0), kY(0, 1, 0), kZ(0, 0, 1);

// A direction in the x-y plane at `degrees` from the x axis.
glm::vec3 in_xy_plane(float degrees) {
  const float radians = glm::radians(degrees);
  return {std::cos(radians), std::sin(radians), 0.0f};
}

// No highlight: K_s = 0, so only the diffuse term of 4.22 is left.
KajiyaKay diffuse_only(float diffuse_power) { return KajiyaKay(diffuse_power, glm::vec3(0.0f), 1.0f); }

// No diffuse: K_d = 0 is passed as the base colour.
glm::vec3 specular_only(const KajiyaKay& model, const HairGeometry& g, const glm::vec3& l) {
  return model.shade(g, l, glm::vec3(0.0f));
}

void expect_near(const glm::vec3& actual, const glm::vec3& expected, float tolerance = 1e-5f) {
  EXPECT_NEAR(actual.r, expected.r, tolerance);
  EXPECT_NEAR(actual.g, expected.g, tolerance);
  EXPECT_NEAR(actual.b, expected.b, tolerance);
}

void expect_finite_and_non_negative(const glm::vec3& c) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(std::isfinite(c[i])) << "channel " << i;
    EXPECT_GE(c[i], 0.0f) << "channel " << i;
  }
}

TEST(KajiyaKay, LightPerpendicularToTheStrandGivesKd) {
  // t.l = 0: (1 - 0)^(P_d/2) = 1 for any P_d; the normalisation the header promises.
  const glm::vec3 kd(0.3f, 0.5f, 0.7f);
  const HairGeometry g{.tangent = kX, .to_eye = kZ};
  expect_near(diffuse_only(1.0f).shade(g, kY, kd), kd);
  expect_near(diffuse_only(10.0f).shade(g, kY, kd), kd);
}

TEST(KajiyaKay, DiffuseAtSixtyDegrees) {
  // t.l = cos 60 = 0.5; 1 - 0.25 = 0.75.
  const glm::vec3 kd(1.0f, 0.5f, 0.25f);
  const HairGeometry g{.tangent = kX, .to_eye = kZ};
  const glm::vec3 l = in_xy_plane(60.0f);
  // P_d = 1: 0.75^(1/2) = 0.8660254
  expect_near(diffuse_only(1.0f).shade(g, l, kd), kd * 0.8660254f);
  // P_d = 10: 0.75^5 = 0.2373047
  expect_near(diffuse_only(10.0f).shade(g, l, kd), kd * 0.2373047f);
}

TEST(KajiyaKay, WholeHalfPowersMatchTheirFractionalNeighbours) {
  // Even powers up to 128 are taken by multiplying (0.75^5 by hand above),
  // odd ones as exp2 of a logarithm. Each even one must be sin^P to float
  // precision and lie between its odd neighbours, as sin^P falls with P.
  const glm::vec3 kd(1.0f);
  const HairGeometry g{.tangent = kX, .to_eye = kZ};
  for (float degrees : {10.0f, 35.0f, 60.0f, 85.0f})
    for (float power = 2.0f; power <= 128.0f; power += 2.0f) {
      const glm::vec3 l = in_xy_plane(degrees);
      const float at = diffuse_only(power).shade(g, l, kd).r;
      const float below = diffuse_only(power - 1.0f).shade(g, l, kd).r;
      const float above = diffuse_only(power + 1.0f).shade(g, l, kd).r;
      // The model's own sin^2 in float, raised in double: what is left is the
      // multiplications' rounding, and the flush to 0 below the normal floats.
      const double sine2 = 1.0f - l.x * l.x, expected = std::pow(sine2, power / 2.0);
      EXPECT_NEAR(at, expected < std::numeric_limits<float>::min() ? 0.0 : expected, 1e-6 * expected)
          << "P " << power << " at " << degrees << " degrees";
      EXPECT_LE(at, below * 1.000001f);
      EXPECT_GE(at, above * 0.999999f);
    }
}

TEST(KajiyaKay, DiffuseIgnoresTheTangentsSign) {
  const glm::vec3 kd(1.0f);
  const glm::vec3 l = in_xy_plane(60.0f);
  const KajiyaKay model = diffuse_only(4.0f);
  expect_near(model.shade({.tangent = kX, .to_eye = kZ}, l, kd),
              model.shade({.tangent = -kX, .to_eye = kZ}, l, kd));
}

TEST(KajiyaKay, SpecularWithTheHalfVectorAtSixtyDegrees) {
  // t on x, l at 30 and e at 90 degrees from it in the x-y plane: h bisects
  // them at 60 degrees, t.h = 0.5, 1 - (t.h)^2 = 0.75.
  const HairGeometry g{.tangent = kX, .to_eye = in_xy_plane(90.0f)};
  const glm::vec3 l = in_xy_plane(30.0f);
  ASSERT_NEAR(glm::dot(kX, glm::normalize(l + g.to_eye)), 0.5f, 1e-6f);
  // P_s = 2: 0.75; P_s = 8: 0.75^4 = 0.31640625
  expect_near(specular_only(KajiyaKay(1.0f, glm::vec3(1.0f), 2.0f), g, l), glm::vec3(0.75f));
  expect_near(specular_only(KajiyaKay(1.0f, glm::vec3(1.0f), 8.0f), g, l), glm::vec3(0.31640625f));
}

// A specular power of 1000 (the default): sin^1000 near the highlight, down
// to the smallest normal floats, and 0 where it would be smaller still.
TEST(KajiyaKay, HighSpecularPowerFallsToZeroOnlyBelowTheNormalFloats) {
  const KajiyaKay model(1.0f, glm::vec3(1.0f), 1000.0f);
  const auto half_vector_at = [](float cosine) { return glm::vec3(cosine, std::sqrt(1.0f - cosine * cosine), 0.0f); };
  // t.h = 0.1: 0.99^500 = 0.0065704
  EXPECT_NEAR(model.specular_term(kX, half_vector_at(0.1f)), 0.0065704f, 2e-6f);
  // sin^2 = 2^-0.24: 2^-120, tiny but a normal float, so not flushed.
  const float cosine = std::sqrt(1.0f - std::exp2(-0.24f));
  const double sine_squared = 1.0 - double(cosine) * cosine;
  EXPECT_NEAR(model.specular_term(kX, half_vector_at(cosine)) / std::pow(sine_squared, 500.0), 1.0, 1e-3);
  // sin^2 = 0.8: 0.8^500 = 2.6e-49, below the normal floats: 0.
  EXPECT_EQ(model.specular_term(kX, half_vector_at(std::sqrt(0.2f))), 0.0f);
  EXPECT_EQ(model.specular_term(kX, kX), 0.0f);
}

TEST(KajiyaKay, SpecularTermSquaresTDotH) {
  // The squared form of 4.22 is the same for a strand pointing the other way;
  // the thesis's unsquared print would give (1 - 0.5) against (1 + 0.5).
  const glm::vec3 l = in_xy_plane(30.0f), e = in_xy_plane(90.0f);
  const KajiyaKay model(1.0f, glm::vec3(1.0f), 2.0f);
  expect_near(specular_only(model, {.tangent = -kX, .to_eye = e}, l), glm::vec3(0.75f));
}

TEST(KajiyaKay, DiffuseAndSpecularAdd) {
  // l at 30 degrees: diffuse (1 - 0.75)^(2/2) = 0.25 of K_d; specular 0.75 of K_s.
  const glm::vec3 kd(0.4f, 0.2f, 0.1f), ks(1.0f, 0.5f, 0.0f);
  const KajiyaKay model(2.0f, ks, 2.0f);
  const glm::vec3 psi = model.shade({.tangent = kX, .to_eye = in_xy_plane(90.0f)},
                                    in_xy_plane(30.0f), kd);
  expect_near(psi, 0.25f * kd + 0.75f * ks);
}

TEST(KajiyaKay, ColourChannelsScaleIndependently) {
  const HairGeometry g{.tangent = kX, .to_eye = in_xy_plane(90.0f)};
  const glm::vec3 l = in_xy_plane(45.0f);
  const KajiyaKay model(3.0f, glm::vec3(0.0f, 0.5f, 1.0f), 20.0f);
  const glm::vec3 reference = model.shade(g, l, glm::vec3(1.0f));
  // Halving red in K_d changes red alone.
  const glm::vec3 less_red = model.shade(g, l, glm::vec3(0.5f, 1.0f, 1.0f));
  const float diffuse = model.diffuse_term(kX, l);
  EXPECT_NEAR(less_red.r, reference.r - 0.5f * diffuse, 1e-6f);
  EXPECT_FLOAT_EQ(less_red.g, reference.g);
  EXPECT_FLOAT_EQ(less_red.b, reference.b);
  // K_s's red is 0: red is diffuse only.
  EXPECT_NEAR(reference.r, diffuse, 1e-6f);
}

TEST(KajiyaKay, SettingsFeedTheModel) {
  ShadeSettings s;
  s.fur_diffuse_power = 1.0f;
  s.fur_specular_r = 0.2f, s.fur_specular_g = 0.4f, s.fur_specular_b = 0.6f;
  s.fur_specular_power = 2.0f;
  const KajiyaKay model(s);
  const glm::vec3 psi = specular_only(model, {.tangent = kX, .to_eye = in_xy_plane(90.0f)},
                                      in_xy_plane(30.0f));
  expect_near(psi, 0.75f * glm::vec3(0.2f, 0.4f, 0.6f));
  expect_near(model.shade({.tangent = kX, .to_eye = kZ}, in_xy_plane(60.0f), glm::vec3(1.0f)),
              glm::vec3(0.8660254f) +
                  specular_only(model, {.tangent = kX, .to_eye = kZ}, in_xy_plane(60.0f)));
}

TEST(KajiyaKay, TangentParallelToTheLightIsDarkNotNaN) {
  const KajiyaKay model(10.0f, glm::vec3(1.0f), 1000.0f);
  // Parallel, antiparallel, and parallel after rounding (t.l a hair above 1).
  const glm::vec3 nearly_x = glm::normalize(glm::vec3(1.0f, 1e-4f, 0.0f));
  for (const glm::vec3& l : {kX, -kX, nearly_x}) {
    const glm::vec3 psi = model.shade({.tangent = kX, .to_eye = kX}, l, glm::vec3(0.3f));
    expect_finite_and_non_negative(psi);
    EXPECT_LT(psi.r + psi.g + psi.b, 1e-3f);
  }
  // Odd powers of the sine must not see a negative base either.
  const KajiyaKay odd(1.0f, glm::vec3(1.0f), 3.0f);
  expect_finite_and_non_negative(odd.shade({.tangent = nearly_x, .to_eye = kX}, kX, glm::vec3(1.0f)));
}

TEST(KajiyaKay, DegenerateVectorsGiveFiniteNonNegativeLight) {
  const KajiyaKay model(10.0f, glm::vec3(1.0f), 1000.0f);
  const glm::vec3 zero(0.0f), kd(0.3f);
  // No tangent or no light: no reflection.
  expect_near(model.shade({.tangent = zero, .to_eye = kZ}, kY, kd), zero, 0.0f);
  expect_near(model.shade({.tangent = kX, .to_eye = kZ}, zero, kd), zero, 0.0f);
  // No eye: h falls back to l; the diffuse term is untouched.
  const glm::vec3 no_eye = model.shade({.tangent = kX, .to_eye = zero}, kY, kd);
  expect_finite_and_non_negative(no_eye);
  EXPECT_GE(no_eye.r, kd.r);
  // Eye straight opposite the light: no half vector, so diffuse only.
  expect_near(model.shade({.tangent = kX, .to_eye = -kY}, kY, kd), kd);
  // Not unit length: normalised first.
  expect_near(model.shade({.tangent = 3.0f * kX, .to_eye = kZ}, 0.5f * kY, kd),
              model.shade({.tangent = kX, .to_eye = kZ}, kY, kd));
}

TEST(KajiyaKay, NeverNegative) {
  const KajiyaKay model(7.0f, glm::vec3(0.8f, 0.6f, 1.0f), 55.0f);
  for (float tangent_degrees = 0.0f; tangent_degrees < 360.0f; tangent_degrees += 15.0f)
    for (float light_degrees = 0.0f; light_degrees < 360.0f; light_degrees += 15.0f) {
      const HairGeometry g{.tangent = in_xy_plane(tangent_degrees),
                           .to_eye = glm::normalize(glm::vec3(0.3f, -0.2f, 1.0f))};
      const glm::vec3 l = glm::normalize(in_xy_plane(light_degrees) + glm::vec3(0, 0, -0.5f));
      expect_finite_and_non_negative(model.shade(g, l, glm::vec3(0.5f, 0.2f, 0.9f)));
    }
}

// The settings key's numbers stay what presets and the thesis's table hold.
static_assert(static_cast<int>(LightingModel::KajiyaKay) == 0 && static_cast<int>(LightingModel::Marschner) == 1 &&
              static_cast<int>(LightingModel::PhysicallyBased) == 2);

TEST(HairModelFactory, LightingModelZeroIsKajiyaKay) {
  ShadeSettings s;
  s.lighting_model = static_cast<LightingModel>(0);
  const auto model = make_hair_model(s, GrowSettings{}.fur_opacity);
  ASSERT_NE(model, nullptr);
  EXPECT_NE(dynamic_cast<const KajiyaKay*>(model.get()), nullptr);
  // It is built from the settings: the defaults' P_d = 10 at t.l = 0.5 gives 0.75^5.
  const glm::vec3 psi = model->shade({.tangent = kX, .to_eye = -kZ}, in_xy_plane(60.0f),
                                     default_fur_color(s));
  const KajiyaKay direct(s);
  expect_near(psi, direct.shade({.tangent = kX, .to_eye = -kZ}, in_xy_plane(60.0f),
                                glm::vec3(0.3f)));
  EXPECT_NEAR(direct.diffuse_term(kX, in_xy_plane(60.0f)), 0.2373047f, 1e-6f);
}

TEST(HairModelFactory, LightingModelsOneAndTwoAreMarschnerAndPhysicallyBased) {
  ShadeSettings s;
  s.lighting_model = static_cast<LightingModel>(1);
  const auto marschner = make_hair_model(s, GrowSettings{}.fur_opacity);
  EXPECT_NE(dynamic_cast<const MarschnerModel*>(marschner.get()), nullptr);
  s.lighting_model = static_cast<LightingModel>(2);
  s.strand_variation = 0.0f;  // one fibre to build, not five
  const auto physical = make_hair_model(s, GrowSettings{}.fur_opacity);
  EXPECT_NE(dynamic_cast<const PhysicalHairModel*>(physical.get()), nullptr);
}

TEST(HairModelFactory, OtherLightingModelsThrowAClearError) {
  ShadeSettings s;
  s.lighting_model = static_cast<LightingModel>(3);
  try {
    make_hair_model(s, GrowSettings{}.fur_opacity);
    FAIL() << "lighting_model 3 should not exist";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("lighting_model 3"), std::string::npos) << message;
    // The models by number and label, from the settings table.
    EXPECT_NE(message.find("0 Kajiya-Kay, 1 Marschner et al., 2 Physically based"), std::string::npos) << message;
  }
  s.lighting_model = static_cast<LightingModel>(-1);
  EXPECT_THROW(make_hair_model(s, GrowSettings{}.fur_opacity), Error);
}

TEST(HairModelFactory, DefaultFurColourIsTheModelsOwn) {
  ShadeSettings s;
  s.fur_diffuse_r = 0.1f, s.fur_diffuse_g = 0.2f, s.fur_diffuse_b = 0.3f;
  expect_near(default_fur_color(s), glm::vec3(0.1f, 0.2f, 0.3f), 0.0f);
  // Marschner et al.: the colour whose absorption is sigma_a_R/G/B.
  s.lighting_model = LightingModel::Marschner;
  expect_near(marschner_absorption_from_color(default_fur_color(s)),
              glm::vec3(s.sigma_a_R, s.sigma_a_G, s.sigma_a_B), 1e-5f);
  // Physically based: its melanin's colour, or fur_diffuse.
  s.lighting_model = LightingModel::PhysicallyBased;
  expect_near(absorption_from_color(default_fur_color(s), s.roughness_azimuthal),
              absorption_from_melanin(s.melanin, s.melanin_redness), 1e-4f);
  s.use_melanin = false;
  expect_near(default_fur_color(s), glm::vec3(0.1f, 0.2f, 0.3f), 0.0f);
}

TEST(KajiyaKay, RougherStrandsHaveWiderHighlights) {
  // h five degrees off the normal plane: P_s = 1000 leaves (1 - cos^2 85)^500 =
  // 0.02 of the highlight, a rougher strand (scale 2, so P_s = 250) 0.39.
  const KajiyaKay model(1.0f, glm::vec3(1.0f), 1000.0f);
  const glm::vec3 e = in_xy_plane(90.0f), l = in_xy_plane(80.0f);
  HairGeometry smooth{.tangent = kX, .to_eye = e}, rough = smooth;
  rough.roughness_scale = 2.0f;
  const float narrow = specular_only(model, smooth, l).r, wide = specular_only(model, rough, l).r;
  EXPECT_GT(wide, narrow);
  const float t_dot_h = glm::dot(kX, glm::normalize(l + e));
  EXPECT_NEAR(wide, std::pow(1.0f - t_dot_h * t_dot_h, 125.0f), 1e-5f);
}

// Plastic -------------------------------------------------------------------

SurfaceSettings plastic(glm::vec3 color, float ka, float kd, float ks) {
  SurfaceSettings s;
  s.underlying_r = color.r, s.underlying_g = color.g, s.underlying_b = color.b;
  s.underlying_ka = ka, s.underlying_kd = kd, s.underlying_ks = ks;
  return s;
}

// The renderer's call for several lights at a point gives each light what
// shade_in_fur gives it alone, bit for bit: the point's share is worked out
// once, not differently. Lights from the front, the side, along the strand,
// of no direction, dimmed, for a rough strand.
TEST(KajiyaKay, ShadingSeveralLightsAtOnceEqualsOneByOne) {
  const KajiyaKay model(2.0f, glm::vec3(0.3f, 0.25f, 0.2f), 40.0f);
  HairGeometry g{.tangent = glm::normalize(glm::vec3(1.0f, 0.2f, 0.1f)), .to_eye = kZ};
  g.roughness_scale = 1.7f;
  const glm::vec3 base(0.6f, 0.4f, 0.2f);
  const std::vector<LightArrival> lights{{glm::vec3(0, 0, 1), 1.0f},
                                         {glm::normalize(glm::vec3(0.3f, -0.8f, 0.5f)), 0.5f},
                                         {g.tangent, 1.0f},
                                         {glm::vec3(0.0f), 1.0f},
                                         {glm::normalize(glm::vec3(-1.0f, 0.0f, 0.2f)), 0.0f}};
  std::vector<glm::vec3> scales(lights.size());
  model.shade_lights(g, base, lights, scales);
  for (std::size_t i = 0; i < lights.size(); ++i)
    EXPECT_EQ(scales[i], model.shade_in_fur(g, lights[i].to_light, base, lights[i].transmittance)) << "light " << i;
  EXPECT_GT(scales[0].r, 0.1f);
}

TEST(Plastic, LitFromTheFrontWithTheEyeInTheMirrorDirection) {
  // Normal z, light 60 degrees off it in the x-z plane (N.L = 0.5), eye in the
  // mirror direction: H = N, so the highlight is at its peak, Ks * 1^10.
  const SurfaceSettings s = plastic({1.0f, 0.5f, 0.25f}, 0.2f, 0.6f, 0.8f);
  const glm::vec3 l(std::sin(glm::radians(60.0f)), 0.0f, 0.5f);
  const glm::vec3 e(-l.x, 0.0f, l.z);
  const glm::vec3 light(2.0f), ambient(0.1f);
  const glm::vec3 cs(1.0f, 0.5f, 0.25f);
  const glm::vec3 expected = cs * 0.2f * ambient + (cs * 0.6f * 0.5f + glm::vec3(0.8f)) * light;
  expect_near(plastic_ambient(ambient, s) + shade_plastic(kZ, e, l, light, s), expected);
}

TEST(Plastic, HighlightFallsOffAsBlinnWithRoughnessPointOne) {
  // Light on the normal, eye 60 degrees off it: H at 30 degrees, N.H = cos 30,
  // highlight cos(30)^(1/0.1) = 0.75^5. No diffuse (Kd = 0) to hide it.
  const SurfaceSettings s = plastic({1.0f, 1.0f, 1.0f}, 0.0f, 0.0f, 1.0f);
  const glm::vec3 e(std::sin(glm::radians(60.0f)), 0.0f, 0.5f);
  const float expected = std::pow(std::cos(glm::radians(30.0f)), 10.0f);  // 0.2373047
  expect_near(shade_plastic(kZ, e, kZ, glm::vec3(1.0f), s), glm::vec3(expected));
  EXPECT_NEAR(expected, 0.2373047f, 1e-6f);
}

TEST(Plastic, LightBehindTheSurfaceGivesOnlyAmbient) {
  const SurfaceSettings s = plastic({1.0f, 0.5f, 0.25f}, 0.2f, 0.6f, 0.8f);
  const glm::vec3 ambient(0.1f);
  // Light below the surface, eye above on the normal: N.H > 0 here, so a
  // highlight without plastic's hemisphere test would leak through.
  const glm::vec3 l = glm::normalize(glm::vec3(0.3f, 0.0f, -1.0f));
  const glm::vec3 e = kZ;
  ASSERT_GT(glm::dot(kZ, glm::normalize(l + e)), 0.0f);
  const glm::vec3 total = plastic_ambient(ambient, s) + shade_plastic(kZ, e, l, glm::vec3(5.0f), s);
  expect_near(total, glm::vec3(1.0f, 0.5f, 0.25f) * 0.2f * ambient);
}

TEST(Plastic, SurfaceSeenFromBehindIsLitFromTheEyesSide) {
  // faceforward: a normal facing away from the eye is turned around first.
  const SurfaceSettings s = plastic({1.0f, 1.0f, 1.0f}, 0.0f, 1.0f, 0.0f);
  expect_near(shade_plastic(-kZ, kZ, kZ, glm::vec3(1.0f), s), glm::vec3(1.0f));
}

TEST(Plastic, DegenerateVectorsGiveFiniteNonNegativeLight) {
  const SurfaceSettings s = plastic({1.0f, 1.0f, 1.0f}, 0.2f, 0.6f, 0.8f);
  const glm::vec3 zero(0.0f), light(1.0f);
  expect_near(shade_plastic(zero, kZ, kZ, light, s), zero, 0.0f);
  expect_near(shade_plastic(kZ, kZ, zero, light, s), zero, 0.0f);
  // No eye: H = L; light on the normal gives Kd + Ks.
  expect_near(shade_plastic(kZ, zero, kZ, light, s), glm::vec3(0.6f + 0.8f));
  // Grazing light: N.L = 0 adds nothing.
  expect_finite_and_non_negative(shade_plastic(kZ, kZ, kX, light, s));
}

}  // namespace
}  // namespace fur
