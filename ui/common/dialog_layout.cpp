#include "dialog_layout.hpp"

namespace fur::ui {
namespace {

using K = ControlKind;

// Fur: what grows and how it is styled.
constexpr SettingControl kStrands[] = {
    // The table allows up to 1e7 for close-ups; the slider spans the usual looks.
    {"hair_density", "_Density", K::automatic, 0, 2000000},
    {"hair_length", "_Length"},
    {"length_variation", "Length variation"},
    {"hair_width", "_Width"},
    {"tip_width", "Tip width"},
    {"fur_opacity", "Opacit_y"},
    {"tip_opacity", "Tip opacity"},
    {"z_coef", "Slope weight"},
};
constexpr SettingControl kStyling[] = {
    {"g_strength", "Styling strength"},
    {"g_x", "Styling direction x", K::automatic, -1, 1},
    {"g_y", "Styling direction y", K::automatic, -1, 1},
    {"g_z", "Styling direction z", K::automatic, -1, 1},
    {"hair_randomness", "Randomness"},
    {"comb_strength", "Comb strength"},
    {"clumping", "Clumping"},
    {"clump_size", "Clump size"},
    {"curl", "Curl"},
    {"curl_turns", "Curl turns"},
    {"seed", "Seed", K::automatic, 0, 1000},
};
constexpr DialogSection kFurSections[] = {
    {"Strands", kStrands},
    {"Styling", kStyling},
};

// Shape: the depth recovered from the photo's shading.
constexpr SettingControl kDepth[] = {
    {"depth_multiply", "Depth"},
    {"shape_prior", "Silhouette inflation"},
    {"edge_rounding", "Edge rounding"},
    {"spat_kernel", "Smoothing size"},
    {"int_kernel", "Smoothing edges"},
    {"sigmoid_n", "Sigmoid exponent"},
    {"magic_iterations", "Shaping passes"},
};
constexpr SettingControl kHighlights[] = {
    {"l_hmax", "Highlight start"},
    {"l_beta", "Highlight reduction"},
    {"l_enhance", "Enhance highlights instead"},
    {"l_alpha", "Enhancement alpha"},
    {"l_enhance_beta", "Enhancement exponent"},
};
constexpr DialogSection kShapeSections[] = {
    {"Shape from shading", kDepth},
    {"Highlights", kHighlights},
};

// Look and colour: the shading model and its parameters.
constexpr SettingControl kShading[] = {
    {"lighting_model", "Lighting mod_el"},
    {"color_from_photo", "Colour from the photo"},
    {"photo_detail", "Photo's colour detail"},
    {"strand_variation", "Strand variation"},
};
constexpr SettingControl kKajiyaKay[] = {
    {"fur_diffuse_r", "Diffuse colour", K::color},
    {"fur_diffuse_power", "Diffuse power"},
    {"fur_specular_r", "Specular colour", K::color},
    {"fur_specular_power", "Specular power"},
};
constexpr SettingControl kMarschner[] = {
    {"alpha_R", "Highlight shift"},
    {"beta_R", "Highlight width"},
    {"eta", "Index of refraction"},
    {"sigma_a_R", "Absorption, red", K::automatic, 0.2, 10},
    {"sigma_a_G", "Absorption, green", K::automatic, 0.2, 10},
    {"sigma_a_B", "Absorption, blue", K::automatic, 0.2, 10},
    {"k_G", "Glint scale"},
    {"w_c", "Caustic width"},
    {"deta", "Caustic fade"},
    {"dh_M", "Caustic limit"},
    {"a", "Eccentricity"},
    {"rotation_frequency", "Rotation frequency"},
    {"rotation_amplitude", "Rotation amplitude"},
    {"multiply_constant", "Light multiplier"},
};
constexpr SettingControl kPhysical[] = {
    {"use_melanin", "Colour from melanin"},
    {"melanin", "Melanin"},
    {"melanin_redness", "Redness"},
    {"roughness_longitudinal", "Roughness along"},
    {"roughness_azimuthal", "Roughness around"},
    {"cuticle_tilt", "Cuticle tilt"},
    {"multiple_scattering", "Multiple scattering"},
};
constexpr SettingControl kSurface[] = {
    {"paint_over_underlying", "Keep the photo under the fur"},
    {"underlying_r", "Surface colour", K::color},
    {"underlying_ks", "Surface specular"},
    {"underlying_kd", "Surface diffuse"},
    {"underlying_ka", "Surface ambient"},
};
constexpr DialogSection kLookSections[] = {
    {"Shading", kShading},
    {"Kajiya-Kay", kKajiyaKay, LightingModel::KajiyaKay},
    {"Marschner et al.", kMarschner, LightingModel::Marschner},
    {"Physically based", kPhysical, LightingModel::PhysicallyBased},
    {"Surface under the fur", kSurface},
};

// Light: the lights found in the photo, and a test light.
constexpr SettingControl kLights[] = {
    {"intensity", "I_ntensity"},
    {"magnitude", "Magnitude", K::automatic, 0, 1000},
    {"light_count", "Light count", K::automatic, 0, 128},
    {"deep_shadows", "Soft shadows through the fur"},
};
constexpr SettingControl kTestLight[] = {
    {"test_light", "Add a test light"},
    {"test_light_x", "Direction x", K::automatic, -1, 1},
    {"test_light_y", "Direction y", K::automatic, -1, 1},
    {"test_light_z", "Direction z", K::automatic, -1, 1},
    {"test_light_r", "Colour", K::color},
};
constexpr DialogSection kLightSections[] = {
    {"Lights from the photo", kLights},
    {"Test light", kTestLight},
};

// Quality: what costs time and memory.
constexpr SettingControl kQuality[] = {
    {"samples", "Samples a pi_xel"},
    {"min_strand_width", "Thinnest strand"},
    {"light_samples", "Lights a point"},
    {"shadowmap_resolution", "Shadow resolution"},
    {"hair_segments", "Strand segments"},
};
constexpr DialogSection kQualitySections[] = {
    {"Rendering", kQuality},
};

constexpr DialogTab kFurTabs[] = {
    {"_Fur", kFurSections},
    {"Sh_ape", kShapeSections},
    {"Loo_k and colour", kLookSections},
    {"L_ight", kLightSections},
    {"_Quality", kQualitySections},
};

// Glass: the material itself, and the same shape recovery.
constexpr SettingControl kGlass[] = {
    {"glass_refraction", "Refrac_tion"},
    {"glass_blur", "_Frosting"},
    {"glass_tint_r", "Ti_nt", K::color},
    {"glass_highlights", "Keep the highlights"},
};
constexpr DialogSection kGlassSections[] = {
    {"Glass", kGlass},
};

constexpr DialogTab kGlassTabs[] = {
    {"_Glass", kGlassSections},
    {"Sh_ape", kShapeSections},
};

}  // namespace

std::span<const DialogTab> fur_dialog_tabs() { return kFurTabs; }
std::span<const DialogTab> glass_dialog_tabs() { return kGlassTabs; }

}  // namespace fur::ui
