#pragma once
// Every parameter of Fur, grouped by the stage that reads it.
//
// Keys keep the names of the thesis's parameter table (appendix 7.2) so that its
// configuration files still load; parameters added beyond the thesis are named in
// the same style. The defaults live here, in the member initialisers, and nowhere
// else: the settings table (settings_table.hpp) reads them from a
// default-constructed Settings when it prints help or writes a preset.
//
// Sizes marked "relative" are fractions of the image's shorter edge and are
// turned into pixels by fur::Scale (scale.hpp).

#include <cmath>
#include <limits>
#include <string>

namespace fur {

// Files named in a preset; command-line options and the plug-in's own inputs win
// over these. Relative paths are relative to the preset file.
struct InputSettings {
  std::string file;              // the photograph
  std::string mask;              // object mask (white = object)
  std::string fur_mask;          // density map
  std::string length_map;
  std::string color_map;
  std::string background_image;  // LDR background for the composite
  std::string output_prefix = "fur";
};

// Thesis section 4.2 plus the shape prior.
struct DepthSettings {
  // Start of the highlights as a fraction of [L_min, L_max] (eq. 4.6); NaN means
  // "auto": found from the derivative of the luminance histogram.
  float l_hmax = std::numeric_limits<float>::quiet_NaN();
  float l_beta = 20.0f;          // exponent of the highlight reduction (4.6)
  bool l_enhance = false;        // use the highlight enhancement (4.5) instead of 4.6
  float l_alpha = 1.0f;          // alpha of eq. 4.5
  float l_enhance_beta = 0.5f;   // beta of eq. 4.5
  float sigmoid_n = 0.73f;       // n of eqs. 4.7 and 4.9
  float spat_kernel = 0.03f;     // relative spatial sigma of the bilateral filter
  float int_kernel = 0.25f;      // intensity sigma, fraction of the sigmoid's [0, 1]
  int magic_iterations = 1;      // applications of the shaping polynomial (4.10)
  float depth_multiply = 1.0f;   // 1: the deepest point rises as high as the mask's inscribed radius
  float shape_prior = 0.6f;      // 0: luminance only (thesis), 1: silhouette inflation only
  float edge_rounding = 0.1f;    // relative width over which the luminance depth rounds to 0 at the silhouette

  bool highlight_start_is_auto() const { return std::isnan(l_hmax); }
};

// Thesis section 4.5.1.
struct LightSettings {
  float magnitude = 100.0f;      // steers how many lights the importance sampling places
  int light_count = 0;           // exactly this many lights from the image; 0: from magnitude
  // Light strength correction; "auto" (NaN): as strong as makes the fur, on
  // average, as bright as the object in the photo.
  float intensity = std::numeric_limits<float>::quiet_NaN();
  int shadowmap_resolution = 512;
  bool deep_shadows = true;      // semi-transparent fur self-shadowing
  bool test_light = false;
  float test_light_x = 0.0f, test_light_y = 0.0f, test_light_z = -1.0f;
  float test_light_r = 1.0f, test_light_g = 1.0f, test_light_b = 1.0f;

  bool intensity_is_auto() const { return std::isnan(intensity); }
};

// Thesis section 4.3.
struct GrowSettings {
  float z_coef = 1.0f;           // weight of the surface's slope in the strand count (4.13)
  float hair_density = 500000.0f;  // strands per unit area, shorter edge = 1
  float hair_length = 0.03f;     // relative
  float hair_width = 0.002f;     // relative, at the root
  float g_strength = 2.0f;       // strength of the styling force
  float g_x = 0.0f, g_y = 1.0f, g_z = 0.0f;  // styling direction
  // Beyond the thesis; the defaults keep its look.
  int hair_segments = 8;         // curve segments a strand
  float hair_randomness = 0.3f;  // size of the random part of the start velocity (4.18)
  float length_variation = 0.0f; // strands are up to this fraction shorter, at random
  float clumping = 0.0f;         // how far tips are drawn toward their clump's centre
  float clump_size = 0.01f;      // relative spacing of the clump centres
  float curl = 0.0f;             // radius of the curl, a fraction of the strand's length
  float curl_turns = 2.0f;       // turns of the curl along a strand
  float comb_strength = 2.0f;    // strength of the direction map's combing force
  float fur_opacity = 0.5f;      // opacity at the root
  float tip_width = 0.2f;        // width at the tip, a fraction of hair_width
  float tip_opacity = 0.2f;      // opacity at the tip, a fraction of fur_opacity
  int seed = 1;                  // same seed, same fur
};

// The shading models lighting_model selects. The numbers are the key's
// values in preset files and settings strings; the settings table gives
// each its label.
enum class LightingModel : int { KajiyaKay = 0, Marschner = 1, PhysicallyBased = 2 };

// Thesis section 4.4.
struct ShadeSettings {
  // Without a colour map: the fur takes the photo's colour under each root
  // (true) or fur_diffuse_r/g/b (false).
  bool color_from_photo = true;
  // How much of the photo's own colour (with its light and highlights) is
  // blended back into the object's reflectance (fur/reflectance.hpp) the
  // fur takes: 0 the reflectance alone, 1 the photo as it is.
  float photo_detail = 0.0f;
  LightingModel lighting_model = LightingModel::KajiyaKay;
  float strand_variation = 0.3f; // random variation of colour and roughness between strands (0: none)
  // Kajiya-Kay (4.22)
  float fur_diffuse_r = 0.3f, fur_diffuse_g = 0.3f, fur_diffuse_b = 0.3f;
  float fur_diffuse_power = 10.0f;
  float fur_specular_r = 1.0f, fur_specular_g = 1.0f, fur_specular_b = 1.0f;
  float fur_specular_power = 1000.0f;
  // Marschner et al. (4.23-4.37); angles in degrees
  float alpha_R = -5.0f;
  float beta_R = 10.0f;
  float eta = 1.55f;
  float sigma_a_R = 0.44f, sigma_a_G = 0.64f, sigma_a_B = 0.9f;
  float k_G = 2.0f;
  float w_c = 25.0f;
  float deta = 0.4f;
  float dh_M = 0.5f;
  float a = 0.85f;
  float rotation_frequency = 3.0f;
  float rotation_amplitude = 3.14f;
  float multiply_constant = 2.0f;
  // Physically based (d'Eon et al. 2011, Chiang et al. 2016); eta above is
  // shared. The defaults are a natural brown fur.
  bool use_melanin = true;             // own colour from melanin (true) or fur_diffuse_r/g/b
  float melanin = 0.65f;               // 0 white .. 1 black
  float melanin_redness = 0.3f;        // share of red pheomelanin
  float roughness_longitudinal = 0.3f; // beta_m
  float roughness_azimuthal = 0.3f;    // beta_n
  float cuticle_tilt = 2.0f;           // degrees
  bool multiple_scattering = true;     // light scattered between strands (dual scattering)
};

// Thesis section 4.5.2.
struct SurfaceSettings {
  bool paint_over_underlying = true;  // 0 paints the plastic shader (the thesis's default), 1 keeps the photo
  float underlying_r = 1.0f, underlying_g = 1.0f, underlying_b = 1.0f;
  float underlying_ks = 1.0f;
  float underlying_kd = 0.3f;
  float underlying_ka = 0.0f;
};

// Beyond the thesis: how finely the renderer samples.
struct RenderSettings {
  int samples = 16;               // jittered samples a pixel
  float min_strand_width = 1.0f;  // strands thinner (pixels) are widened to this, opacity scaled down
  int light_samples = 8;          // lights each strand point is shaded by, chosen by their energy
};

// Beyond the fur: the glass material (Khan et al. 2006, thesis section 2.4.3).
struct GlassSettings {
  float glass_refraction = 20.0f;  // s of eqs. 2.1, 2.2: pixels of offset per unit of depth slope
  float glass_blur = 0.0f;         // translucency: blur of what is seen through, relative (0 clear)
  float glass_tint_r = 1.0f, glass_tint_g = 1.0f, glass_tint_b = 1.0f;
  bool glass_highlights = true;    // the photo's highlights pasted back on top
};

struct Settings {
  InputSettings input;
  DepthSettings depth;
  LightSettings light;
  GrowSettings grow;
  ShadeSettings shade;
  SurfaceSettings surface;
  RenderSettings render;
  GlassSettings glass;
};

}  // namespace fur
