// The table of every setting (thesis appendix 7.2 plus Fur's own keys).

#include "fur/settings_table.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <sstream>
#include <type_traits>

#include "fur/error.hpp"
#include "settings/excerpt.hpp"

namespace fur {
namespace {

// Where a key's value lives in Settings, as a plain function pointer.
#define FUR_FIELD(member) [](Settings& s) -> SettingField { return &s.member; }

constexpr std::string_view kFiles = "Files";
constexpr std::string_view kDepth = "Depth recovery";
constexpr std::string_view kLight = "Lights and shadows";
constexpr std::string_view kTestLight = "Test light";
constexpr std::string_view kShape = "Hair shape";
constexpr std::string_view kShading = "Fur shading";
constexpr std::string_view kKajiya = "Kajiya-Kay model";
constexpr std::string_view kMarschner = "Marschner model";
constexpr std::string_view kPhysical = "Physically based model";
constexpr std::string_view kSurface = "Underlying surface";
constexpr std::string_view kQuality = "Quality";
constexpr std::string_view kGlass = "Glass";

constexpr std::array<int, 5> kShadowmapSizes = {256, 512, 1024, 2048, 4096};
constexpr std::array<int, 3> kLightingModels = {static_cast<int>(LightingModel::KajiyaKay),
                                                static_cast<int>(LightingModel::Marschner),
                                                static_cast<int>(LightingModel::PhysicallyBased)};
constexpr std::array<std::string_view, 3> kLightingModelLabels = {"Kajiya-Kay", "Marschner et al.",
                                                                  "Physically based"};

using T = SettingType;

const SettingInfo kTable[] = {
    // Files
    {.key = "file", .group = kFiles, .type = T::text,
     .description = "the photograph to add fur to", .field = FUR_FIELD(input.file)},
    {.key = "mask", .group = kFiles, .type = T::text,
     .description = "grayscale mask of the object (white = object); default: the image's alpha",
     .field = FUR_FIELD(input.mask)},
    {.key = "fur_mask", .group = kFiles, .type = T::text,
     .description = "grayscale density map (white = full hair_density, black = no fur)",
     .field = FUR_FIELD(input.fur_mask)},
    {.key = "length_map", .group = kFiles, .type = T::text,
     .description = "grayscale map that scales hair_length", .field = FUR_FIELD(input.length_map)},
    {.key = "color_map", .group = kFiles, .type = T::text,
     .description = "RGB image that sets the fur colour", .field = FUR_FIELD(input.color_map)},
    {.key = "background_image", .group = kFiles, .type = T::text,
     .description = "LDR background for the composite; default: the photo (tone-mapped if HDR)",
     .field = FUR_FIELD(input.background_image)},
    {.key = "output_prefix", .group = kFiles, .type = T::text,
     .description = "prefix of the output files when no -o is given",
     .field = FUR_FIELD(input.output_prefix)},

    // Depth recovery (section 4.2)
    {.key = "l_hmax", .group = kDepth, .type = T::number, .min = 0, .max = 1, .allows_auto = true,
     .description = "start of the highlights as a fraction of the luminance range (4.6); "
                    "auto: from the luminance histogram's derivative",
     .field = FUR_FIELD(depth.l_hmax)},
    {.key = "l_beta", .group = kDepth, .type = T::number, .min = 1, .max = 50,
     .description = "exponent of the highlight reduction (4.6)", .field = FUR_FIELD(depth.l_beta)},
    {.key = "l_enhance", .group = kDepth, .type = T::toggle, .from_thesis = false,
     .description = "1: enhance highlights (4.5) instead of reducing them (4.6)",
     .field = FUR_FIELD(depth.l_enhance)},
    {.key = "l_alpha", .group = kDepth, .type = T::number, .min = 0.01, .max = 10,
     .from_thesis = false, .description = "alpha of the highlight enhancement (4.5)",
     .field = FUR_FIELD(depth.l_alpha)},
    {.key = "l_enhance_beta", .group = kDepth, .type = T::number, .min = 0.01, .max = 50,
     .from_thesis = false, .description = "exponent of the highlight enhancement (4.5)",
     .field = FUR_FIELD(depth.l_enhance_beta)},
    {.key = "sigmoid_n", .group = kDepth, .type = T::number, .min = 0.1, .max = 3,
     .from_thesis = false, .description = "exponent n of the sigmoid compression (4.7, 4.9)",
     .field = FUR_FIELD(depth.sigmoid_n)},
    {.key = "spat_kernel", .group = kDepth, .type = T::number, .min = 0.001, .max = 1,
     .unit = "relative", .description = "spatial kernel size of the bilateral filter",
     .field = FUR_FIELD(depth.spat_kernel)},
    {.key = "int_kernel", .group = kDepth, .type = T::number, .min = 0.001, .max = 1,
     .description = "intensity kernel size of the bilateral filter, fraction of the intensity range",
     .field = FUR_FIELD(depth.int_kernel)},
    {.key = "magic_iterations", .group = kDepth, .type = T::integer, .min = 0, .max = 5,
     .description = "how many times the shaping polynomial (4.10) is applied",
     .field = FUR_FIELD(depth.magic_iterations)},
    {.key = "depth_multiply", .group = kDepth, .type = T::number, .min = 0, .max = 1,
     .description = "depth scale; 1: the highest point rises as high as the mask's inscribed radius",
     .field = FUR_FIELD(depth.depth_multiply)},
    {.key = "shape_prior", .group = kDepth, .type = T::number, .min = 0, .max = 1,
     .from_thesis = false,
     .description = "weight of the silhouette inflation against the luminance depth "
                    "(0: luminance only, as the thesis; 1: silhouette only)",
     .field = FUR_FIELD(depth.shape_prior)},
    {.key = "edge_rounding", .group = kDepth, .type = T::number, .min = 0, .max = 0.5,
     .from_thesis = false, .unit = "relative",
     .description = "width over which the luminance depth rounds off to 0 at the silhouette",
     .field = FUR_FIELD(depth.edge_rounding)},

    // Lights and shadows (section 4.5.1)
    {.key = "magnitude", .group = kLight, .type = T::number, .min = 0, .max = 100000,
     .description = "magnitude of the light sampling: more gives more lights",
     .field = FUR_FIELD(light.magnitude)},
    {.key = "light_count", .group = kLight, .type = T::integer, .min = 0, .max = 1024,
     .from_thesis = false, .description = "exactly this many lights from the image (0: as magnitude asks)",
     .field = FUR_FIELD(light.light_count)},
    {.key = "intensity", .group = kLight, .type = T::number, .min = 0.1, .max = 50, .allows_auto = true,
     .description = "light intensity correction; auto: the fur as bright on average as the object in the photo",
     .field = FUR_FIELD(light.intensity)},
    {.key = "shadowmap_resolution", .group = kLight, .type = T::choice, .choices = kShadowmapSizes,
     .description = "resolution of the fur shadow volume", .field = FUR_FIELD(light.shadowmap_resolution)},
    {.key = "deep_shadows", .group = kLight, .type = T::toggle,
     .description = "1: soft shadows through semi-transparent fur, 0: opaque shadows",
     .field = FUR_FIELD(light.deep_shadows)},
    {.key = "test_light", .group = kTestLight, .type = T::toggle,
     .description = "1: add a distant test light", .field = FUR_FIELD(light.test_light)},
    {.key = "test_light_x", .group = kTestLight, .type = T::number, .min = -1e6, .max = 1e6,
     .description = "direction of the test light, x (normalised; not all zero)",
     .field = FUR_FIELD(light.test_light_x)},
    {.key = "test_light_y", .group = kTestLight, .type = T::number, .min = -1e6, .max = 1e6,
     .description = "direction of the test light, y", .field = FUR_FIELD(light.test_light_y)},
    {.key = "test_light_z", .group = kTestLight, .type = T::number, .min = -1e6, .max = 1e6,
     .description = "direction of the test light, z", .field = FUR_FIELD(light.test_light_z)},
    {.key = "test_light_r", .group = kTestLight, .type = T::number, .min = 0, .max = 1,
     .description = "colour of the test light, red", .field = FUR_FIELD(light.test_light_r)},
    {.key = "test_light_g", .group = kTestLight, .type = T::number, .min = 0, .max = 1,
     .description = "colour of the test light, green", .field = FUR_FIELD(light.test_light_g)},
    {.key = "test_light_b", .group = kTestLight, .type = T::number, .min = 0, .max = 1,
     .description = "colour of the test light, blue", .field = FUR_FIELD(light.test_light_b)},

    // Hair shape (section 4.3)
    {.key = "z_coef", .group = kShape, .type = T::number, .min = 0, .max = 1,
     .description = "weight of the surface's slope in the strand count (0: ignore z, 1: full)",
     .field = FUR_FIELD(grow.z_coef)},
    {.key = "hair_density", .group = kShape, .type = T::number, .min = 0, .max = 10000000,
     .description = "strands per unit area (the unit: the image's shorter edge, or an eighth of the longer "
                    "if more)",
     .field = FUR_FIELD(grow.hair_density)},
    {.key = "hair_length", .group = kShape, .type = T::number, .min = 0, .max = 0.1,
     .unit = "relative", .description = "length of a strand", .field = FUR_FIELD(grow.hair_length)},
    {.key = "hair_width", .group = kShape, .type = T::number, .min = 0, .max = 0.02,
     .unit = "relative", .description = "width of a strand at the root",
     .field = FUR_FIELD(grow.hair_width)},
    {.key = "g_strength", .group = kShape, .type = T::number, .min = 0, .max = 5,
     .description = "strength of the styling force", .field = FUR_FIELD(grow.g_strength)},
    {.key = "g_x", .group = kShape, .type = T::number, .min = -1e6, .max = 1e6,
     .description = "direction of the styling force, x (normalised; not all zero)",
     .field = FUR_FIELD(grow.g_x)},
    {.key = "g_y", .group = kShape, .type = T::number, .min = -1e6, .max = 1e6,
     .description = "direction of the styling force, y (down in the image)",
     .field = FUR_FIELD(grow.g_y)},
    {.key = "g_z", .group = kShape, .type = T::number, .min = -1e6, .max = 1e6,
     .description = "direction of the styling force, z (toward the camera)",
     .field = FUR_FIELD(grow.g_z)},
    {.key = "hair_segments", .group = kShape, .type = T::integer, .min = 1, .max = 32,
     .from_thesis = false, .description = "curve segments a strand",
     .field = FUR_FIELD(grow.hair_segments)},
    {.key = "hair_randomness", .group = kShape, .type = T::number, .min = 0, .max = 2,
     .from_thesis = false, .description = "random part of a strand's start direction",
     .field = FUR_FIELD(grow.hair_randomness)},
    {.key = "length_variation", .group = kShape, .type = T::number, .min = 0, .max = 1,
     .from_thesis = false, .description = "strands are up to this fraction shorter, at random",
     .field = FUR_FIELD(grow.length_variation)},
    {.key = "clumping", .group = kShape, .type = T::number, .min = 0, .max = 1,
     .from_thesis = false, .description = "how far the tips are drawn toward their clump's centre",
     .field = FUR_FIELD(grow.clumping)},
    {.key = "clump_size", .group = kShape, .type = T::number, .min = 0.001, .max = 0.2,
     .from_thesis = false, .unit = "relative", .description = "spacing of the clump centres",
     .field = FUR_FIELD(grow.clump_size)},
    {.key = "curl", .group = kShape, .type = T::number, .min = 0, .max = 0.5,
     .from_thesis = false, .description = "radius of the curl or wave, a fraction of the strand's length",
     .field = FUR_FIELD(grow.curl)},
    {.key = "curl_turns", .group = kShape, .type = T::number, .min = 0, .max = 20,
     .from_thesis = false, .description = "turns of the curl along a strand",
     .field = FUR_FIELD(grow.curl_turns)},
    {.key = "comb_strength", .group = kShape, .type = T::number, .min = 0, .max = 5,
     .from_thesis = false, .description = "strength of the direction map's combing force",
     .field = FUR_FIELD(grow.comb_strength)},
    {.key = "tip_width", .group = kShape, .type = T::number, .min = 0, .max = 1,
     .from_thesis = false, .description = "width at the tip, a fraction of hair_width",
     .field = FUR_FIELD(grow.tip_width)},
    {.key = "tip_opacity", .group = kShape, .type = T::number, .min = 0, .max = 1,
     .from_thesis = false, .description = "opacity at the tip, a fraction of fur_opacity",
     .field = FUR_FIELD(grow.tip_opacity)},
    {.key = "seed", .group = kShape, .type = T::integer, .min = 0, .max = 2147483647,
     .from_thesis = false, .description = "seed of every random choice: same seed, same fur",
     .field = FUR_FIELD(grow.seed)},

    // Fur shading (section 4.4)
    {.key = "fur_opacity", .group = kShading, .type = T::number, .min = 0, .max = 1,
     .description = "opacity of a strand at its root", .field = FUR_FIELD(grow.fur_opacity)},
    {.key = "color_from_photo", .group = kShading, .type = T::toggle, .from_thesis = false,
     .description = "without a color_map: 1 the fur takes the photo's colour under each root, 0 fur_diffuse_r/g/b",
     .field = FUR_FIELD(shade.color_from_photo)},
    {.key = "photo_detail", .group = kShading, .type = T::number, .min = 0, .max = 1, .from_thesis = false,
     .description = "with colour from the photo: share of the photo's own colour (its light and highlights) "
                    "blended into the object's reflectance (0: the reflectance alone)",
     .field = FUR_FIELD(shade.photo_detail)},
    {.key = "lighting_model", .group = kShading, .type = T::choice, .choices = kLightingModels,
     .choice_labels = kLightingModelLabels,
     .description = "0: Kajiya-Kay, 1: Marschner et al., 2: physically based (d'Eon et al., Chiang et al.)",
     .field = FUR_FIELD(shade.lighting_model)},
    {.key = "strand_variation", .group = kShading, .type = T::number, .min = 0, .max = 0.5,
     .from_thesis = false,
     .description = "random variation of colour and roughness between strands, a fraction (0: uniform fur)",
     .field = FUR_FIELD(shade.strand_variation)},
    {.key = "fur_diffuse_r", .group = kKajiya, .type = T::number, .min = 0, .max = 1,
     .description = "diffuse colour, red", .field = FUR_FIELD(shade.fur_diffuse_r)},
    {.key = "fur_diffuse_g", .group = kKajiya, .type = T::number, .min = 0, .max = 1,
     .description = "diffuse colour, green", .field = FUR_FIELD(shade.fur_diffuse_g)},
    {.key = "fur_diffuse_b", .group = kKajiya, .type = T::number, .min = 0, .max = 1,
     .description = "diffuse colour, blue", .field = FUR_FIELD(shade.fur_diffuse_b)},
    {.key = "fur_diffuse_power", .group = kKajiya, .type = T::number, .min = 1, .max = 10000,
     .description = "power of the diffuse term", .field = FUR_FIELD(shade.fur_diffuse_power)},
    {.key = "fur_specular_r", .group = kKajiya, .type = T::number, .min = 0, .max = 1,
     .description = "specular colour, red", .field = FUR_FIELD(shade.fur_specular_r)},
    {.key = "fur_specular_g", .group = kKajiya, .type = T::number, .min = 0, .max = 1,
     .description = "specular colour, green", .field = FUR_FIELD(shade.fur_specular_g)},
    {.key = "fur_specular_b", .group = kKajiya, .type = T::number, .min = 0, .max = 1,
     .description = "specular colour, blue", .field = FUR_FIELD(shade.fur_specular_b)},
    {.key = "fur_specular_power", .group = kKajiya, .type = T::number, .min = 1, .max = 10000,
     .description = "power of the specular term", .field = FUR_FIELD(shade.fur_specular_power)},
    {.key = "alpha_R", .group = kMarschner, .type = T::number, .min = -10, .max = -5,
     .unit = "degrees", .description = "longitudinal shift of the R lobe",
     .field = FUR_FIELD(shade.alpha_R)},
    {.key = "beta_R", .group = kMarschner, .type = T::number, .min = 5, .max = 10,
     .unit = "degrees", .description = "longitudinal width of the R lobe",
     .field = FUR_FIELD(shade.beta_R)},
    {.key = "eta", .group = kMarschner, .type = T::number, .min = 1, .max = 1.9,
     .description = "index of refraction of the hair (the physically based model's too)",
     .field = FUR_FIELD(shade.eta)},
    {.key = "sigma_a_R", .group = kMarschner, .type = T::number, .min = 0.2, .max = 1e6,
     .description = "absorption, red", .field = FUR_FIELD(shade.sigma_a_R)},
    {.key = "sigma_a_G", .group = kMarschner, .type = T::number, .min = 0.2, .max = 1e6,
     .description = "absorption, green", .field = FUR_FIELD(shade.sigma_a_G)},
    {.key = "sigma_a_B", .group = kMarschner, .type = T::number, .min = 0.2, .max = 1e6,
     .description = "absorption, blue", .field = FUR_FIELD(shade.sigma_a_B)},
    {.key = "k_G", .group = kMarschner, .type = T::number, .min = 0.5, .max = 5,
     .description = "glint scale factor", .field = FUR_FIELD(shade.k_G)},
    {.key = "w_c", .group = kMarschner, .type = T::number, .min = 10, .max = 25,
     .unit = "degrees", .description = "azimuthal width of the caustics", .field = FUR_FIELD(shade.w_c)},
    {.key = "deta", .group = kMarschner, .type = T::number, .min = 0.2, .max = 0.4,
     .description = "fade range of the caustics", .field = FUR_FIELD(shade.deta)},
    {.key = "dh_M", .group = kMarschner, .type = T::number, .min = 0.1, .max = 1,
     .description = "intensity limit of the caustics", .field = FUR_FIELD(shade.dh_M)},
    {.key = "a", .group = kMarschner, .type = T::number, .min = 0.85, .max = 1,
     .description = "eccentricity of the hair's cross-section", .field = FUR_FIELD(shade.a)},
    {.key = "rotation_frequency", .group = kMarschner, .type = T::number, .min = 0, .max = 10,
     .description = "frequency of the random rotations along a strand",
     .field = FUR_FIELD(shade.rotation_frequency)},
    {.key = "rotation_amplitude", .group = kMarschner, .type = T::number, .min = 0, .max = 6.28,
     .unit = "radians", .description = "largest random rotation along a strand",
     .field = FUR_FIELD(shade.rotation_amplitude)},
    {.key = "multiply_constant", .group = kMarschner, .type = T::number, .min = 1, .max = 100,
     .description = "multiplier of the computed light", .field = FUR_FIELD(shade.multiply_constant)},

    // Physically based model (d'Eon et al. 2011, Chiang et al. 2016)
    {.key = "use_melanin", .group = kPhysical, .type = T::toggle, .from_thesis = false,
     .description = "the fur's own colour (without a color_map or the photo's): 1 from melanin and "
                    "melanin_redness, 0 from fur_diffuse_r/g/b",
     .field = FUR_FIELD(shade.use_melanin)},
    {.key = "melanin", .group = kPhysical, .type = T::number, .min = 0, .max = 1, .from_thesis = false,
     .description = "pigment of the hair: 0 white, 1 black", .field = FUR_FIELD(shade.melanin)},
    {.key = "melanin_redness", .group = kPhysical, .type = T::number, .min = 0, .max = 1,
     .from_thesis = false, .description = "share of red pheomelanin in the pigment: 0 brown-black, 1 red",
     .field = FUR_FIELD(shade.melanin_redness)},
    {.key = "roughness_longitudinal", .group = kPhysical, .type = T::number, .min = 0.1, .max = 1,
     .from_thesis = false, .description = "spread of the highlights along the strand (beta_m)",
     .field = FUR_FIELD(shade.roughness_longitudinal)},
    {.key = "roughness_azimuthal", .group = kPhysical, .type = T::number, .min = 0.1, .max = 1,
     .from_thesis = false, .description = "spread of the light around the strand (beta_n)",
     .field = FUR_FIELD(shade.roughness_azimuthal)},
    {.key = "cuticle_tilt", .group = kPhysical, .type = T::number, .min = 0, .max = 10,
     .from_thesis = false, .unit = "degrees",
     .description = "tilt of the cuticle scales, which shifts the highlights toward the root",
     .field = FUR_FIELD(shade.cuticle_tilt)},
    {.key = "multiple_scattering", .group = kPhysical, .type = T::toggle, .from_thesis = false,
     .description = "1: light scattered between strands (dual scattering), which keeps light fur bright",
     .field = FUR_FIELD(shade.multiple_scattering)},

    // Underlying surface (section 4.5.2)
    {.key = "paint_over_underlying", .group = kSurface, .type = T::toggle,
     .description = "0: paint the surface with the plastic shader, 1: keep the photo's colours",
     .field = FUR_FIELD(surface.paint_over_underlying)},
    {.key = "underlying_r", .group = kSurface, .type = T::number, .min = 0, .max = 1,
     .description = "surface colour, red", .field = FUR_FIELD(surface.underlying_r)},
    {.key = "underlying_g", .group = kSurface, .type = T::number, .min = 0, .max = 1,
     .description = "surface colour, green", .field = FUR_FIELD(surface.underlying_g)},
    {.key = "underlying_b", .group = kSurface, .type = T::number, .min = 0, .max = 1,
     .description = "surface colour, blue", .field = FUR_FIELD(surface.underlying_b)},
    {.key = "underlying_ks", .group = kSurface, .type = T::number, .min = 0, .max = 1,
     .description = "specular constant of the surface", .field = FUR_FIELD(surface.underlying_ks)},
    {.key = "underlying_kd", .group = kSurface, .type = T::number, .min = 0, .max = 1,
     .description = "diffuse constant of the surface", .field = FUR_FIELD(surface.underlying_kd)},
    {.key = "underlying_ka", .group = kSurface, .type = T::number, .min = 0, .max = 1,
     .description = "ambient constant of the surface", .field = FUR_FIELD(surface.underlying_ka)},

    // Quality (Fur's own)
    {.key = "samples", .group = kQuality, .type = T::integer, .min = 1, .max = 256,
     .from_thesis = false, .description = "jittered samples a pixel (anti-aliasing)",
     .field = FUR_FIELD(render.samples)},
    {.key = "min_strand_width", .group = kQuality, .type = T::number, .min = 0.25, .max = 4,
     .from_thesis = false, .unit = "pixels",
     .description = "thinner strands are drawn this wide with their opacity scaled down alike",
     .field = FUR_FIELD(render.min_strand_width)},
    {.key = "light_samples", .group = kQuality, .type = T::integer, .min = 1, .max = 64, .from_thesis = false,
     .description = "lights each strand point is shaded by, chosen by their energy (all when there are fewer)",
     .field = FUR_FIELD(render.light_samples)},

    // Glass (Khan et al. 2006, section 2.4.3)
    {.key = "glass_refraction", .group = kGlass, .type = T::number, .min = 0, .max = 500, .from_thesis = false,
     .description = "refraction strength: pixels the background shifts per unit of depth slope (s of 2.1, 2.2)",
     .field = FUR_FIELD(glass.glass_refraction)},
    {.key = "glass_blur", .group = kGlass, .type = T::number, .min = 0, .max = 0.1, .from_thesis = false,
     .description = "translucency: blur of what shows through, relative to the shorter edge (0 clear)",
     .field = FUR_FIELD(glass.glass_blur)},
    {.key = "glass_tint_r", .group = kGlass, .type = T::number, .min = 0, .max = 1, .from_thesis = false,
     .description = "glass tint, red", .field = FUR_FIELD(glass.glass_tint_r)},
    {.key = "glass_tint_g", .group = kGlass, .type = T::number, .min = 0, .max = 1, .from_thesis = false,
     .description = "glass tint, green", .field = FUR_FIELD(glass.glass_tint_g)},
    {.key = "glass_tint_b", .group = kGlass, .type = T::number, .min = 0, .max = 1, .from_thesis = false,
     .description = "glass tint, blue", .field = FUR_FIELD(glass.glass_tint_b)},
    {.key = "glass_highlights", .group = kGlass, .type = T::toggle, .from_thesis = false,
     .description = "1: the photo's highlights (found from the luminance histogram) go back on top",
     .field = FUR_FIELD(glass.glass_highlights)},
};

#undef FUR_FIELD

// Shortest text that reads back as the same float.
std::string format_number(double value) {
  char buffer[32];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, static_cast<float>(value));
  return std::string(buffer, end);
}

// A whole number written exactly (format_number's float would print
// 2147483647 as 2147483648).
std::string format_whole(double value) { return std::to_string(static_cast<long long>(value)); }

// Integers are read as 64-bit, so that one beyond an int's range is reported
// as out of the setting's range rather than as not a number.
template <typename Number>
Number parse_number(std::string_view text) {
  Number value{};
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty())
    throw Error("'" + excerpt(text) + "' is not " +
                (std::is_integral_v<Number> ? "a whole number" : "a number"));
  return value;
}

void check_range(const SettingInfo& info, double value) {
  if (!std::isfinite(value) || value < info.min || value > info.max)
    throw Error((info.type == SettingType::integer ? format_whole(value) : format_number(value)) +
                " is out of range (" + describe_range(info) + ")");
}

// No value has a use for a control character (a newline in output_prefix
// would name files across lines), and a NUL would cut every message that
// quotes the value short.
void check_printable(std::string_view text) {
  for (std::size_t i = 0; i < text.size(); ++i)
    if (is_control_character(text[i]))
      throw Error("'" + excerpt(text) + "' holds an invalid character (control character " +
                  excerpt(text.substr(i, 1)) + " at position " + std::to_string(i + 1) + ")");
}

// Sets a bool, an int or an enum field (the field's kind decides).
template <typename Field>
void store_whole(Field* field, int value) {
  *field = static_cast<Field>(value);
}

}  // namespace

std::span<const SettingInfo> settings_table() { return kTable; }

const SettingInfo* find_setting(std::string_view key) {
  for (const SettingInfo& info : kTable)
    if (info.key == key) return &info;
  return nullptr;
}

std::string describe_range(const SettingInfo& info) {
  switch (info.type) {
    case SettingType::number:
      return format_number(info.min) + " - " + format_number(info.max) +
             (info.allows_auto ? ", or auto" : "");
    case SettingType::integer:
      return format_whole(info.min) + " - " + format_whole(info.max) + ", whole";
    case SettingType::toggle:
      return "0, 1";
    case SettingType::choice: {
      std::string out;
      for (int c : info.choices) out += (out.empty() ? "" : ", ") + std::to_string(c);
      return out;
    }
    case SettingType::text:
      return "text";
  }
  return {};
}

std::string format_setting(const SettingInfo& info, const Settings& settings) {
  // The table's accessors take a mutable Settings; reading through them is safe.
  SettingField field = info.field_of(const_cast<Settings&>(settings));
  return std::visit(
      [&](auto* value) -> std::string {
        using V = std::remove_pointer_t<decltype(value)>;
        if constexpr (std::is_same_v<V, std::string>) return *value;
        else if constexpr (std::is_same_v<V, float>)
          return (info.allows_auto && std::isnan(*value)) ? "auto" : format_number(*value);
        else return std::to_string(static_cast<int>(*value));
      },
      field);
}

void parse_setting(const SettingInfo& info, std::string_view text, Settings& settings) {
  check_printable(text);
  SettingField field = info.field_of(settings);
  switch (info.type) {
    case SettingType::text:
      *std::get<std::string*>(field) = std::string(text);
      return;
    case SettingType::number: {
      if (info.allows_auto && text == "auto") {
        *std::get<float*>(field) = std::numeric_limits<float>::quiet_NaN();
        return;
      }
      double value = parse_number<double>(text);
      check_range(info, value);
      *std::get<float*>(field) = static_cast<float>(value);
      return;
    }
    case SettingType::integer:
    case SettingType::toggle:
    case SettingType::choice: {
      const long long whole = parse_number<long long>(text);
      if (info.type == SettingType::toggle && whole != 0 && whole != 1)
        throw Error("'" + excerpt(text) + "' must be 0 or 1");
      if (info.type == SettingType::integer) check_range(info, static_cast<double>(whole));
      if (info.type == SettingType::choice &&
          std::find(info.choices.begin(), info.choices.end(), whole) == info.choices.end())
        throw Error(std::to_string(whole) + " is not one of " + describe_range(info));
      const int value = static_cast<int>(whole);  // in range: checked above
      std::visit(
          [&](auto* f) {
            using V = std::remove_pointer_t<decltype(f)>;
            if constexpr (std::is_same_v<V, int> || std::is_same_v<V, bool> || std::is_enum_v<V>) store_whole(f, value);
          },
          field);
      return;
    }
  }
}

std::string format_settings_table() {
  const Settings defaults;
  std::ostringstream out;
  out << "Settings (preset files: one 'key = value' a line, '#' comments; "
         "command line: --set key=value).\n"
         "Relative sizes are fractions of the image's shorter edge. "
         "Keys marked * are Fur's own, the rest are the thesis's (appendix 7.2).\n";
  std::string_view group;
  for (const SettingInfo& info : kTable) {
    if (info.group != group) {
      group = info.group;
      out << "\n" << group << "\n";
    }
    std::string name = std::string(info.key) + (info.from_thesis ? "" : "*");
    std::string value = format_setting(info, defaults);
    if (value.empty()) value = "\"\"";
    out << "  " << name << std::string(name.size() < 22 ? 22 - name.size() : 1, ' ')
        << value << std::string(value.size() < 10 ? 10 - value.size() : 1, ' ')
        << "[" << describe_range(info) << (info.unit.empty() ? "" : "; ") << info.unit << "]  "
        << info.description << "\n";
  }
  return out.str();
}

}  // namespace fur
