#pragma once
// Photos of a sphere under coloured light, made by the tests themselves, and
// the measures the issue judges fur colour by.

#include <functional>

#include <glm/vec3.hpp>

#include "fur/image.hpp"

namespace fur::test {

struct Photo {
  Image rgb;   // linear light, clamped to [0, 1] like an LDR photo
  Image mask;  // the sphere, anti-aliased
};

// The sphere's albedo at pixel (x, y); its default is uniform.
using Albedo = std::function<glm::vec3(int x, int y)>;

// A width x height photo of a diffuse sphere (radius 0.35 of the shorter
// edge, centred) and a grey background (albedo 0.5), both lit by `light`
// (linear RGB) from the upper left front plus a tenth of it as ambient light.
Photo lit_sphere(int width, int height, glm::vec3 light, const Albedo& albedo);
Photo lit_sphere(int width, int height, glm::vec3 light, glm::vec3 albedo);

// A window mirrored on the sphere: a sharp rectangle of `radiance` (linear
// RGB) whose upper left corner is (x, y).
void paint_reflection(Photo& photo, int x, int y, int width, int height, glm::vec3 radiance);

// The Rec. 709 luminance of a linear colour (rec709_luminance).
float luminance(glm::vec3 c);

// The mean colour over the object, each pixel weighted by the mask times
// `alpha` (1 channel; none: the mask alone).
glm::vec3 mean_color(const Image& rgb, const Image& mask, const Image* alpha = nullptr);

// CIE 1976 colour difference of two linear Rec. 709 colours after scaling
// `b` to the luminance of `a` (so only hue and saturation count).
double delta_e_at_equal_luminance(glm::vec3 a, glm::vec3 b);

// The mirror measure: log(mean luminance of the brightest 3 % of the
// object's pixels in `reference` / mean luminance of the object's pixels 6 to
// 16 pixels away from them), both means taken in `image`.
double highlight_log_contrast(const Image& image, const Image& reference, const Image& mask);

}  // namespace fur::test
