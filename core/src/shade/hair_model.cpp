#include "shade/hair_model.hpp"

#include <string>

#include "fur/error.hpp"
#include "fur/settings_table.hpp"
#include "shade/hair_color.hpp"
#include "shade/kajiya_kay.hpp"
#include "shade/marschner_model.hpp"
#include "shade/physical_hair_model.hpp"

namespace fur {
namespace {

// "0 Kajiya-Kay, 1 Marschner et al., ...", from the settings table.
std::string known_models() {
  const SettingInfo& info = *find_setting("lighting_model");
  std::string text;
  for (std::size_t i = 0; i < info.choices.size(); ++i)
    text += (i > 0 ? ", " : "") + std::to_string(info.choices[i]) + " " + std::string(info.choice_labels[i]);
  return text;
}

}  // namespace

std::unique_ptr<HairModel> make_hair_model(const ShadeSettings& settings, float strand_opacity) {
  switch (settings.lighting_model) {
    case LightingModel::KajiyaKay: return std::make_unique<KajiyaKay>(settings);
    case LightingModel::Marschner: return std::make_unique<MarschnerModel>(settings);
    case LightingModel::PhysicallyBased: return std::make_unique<PhysicalHairModel>(settings, strand_opacity);
    default:
      throw Error("lighting_model " + std::to_string(static_cast<int>(settings.lighting_model)) +
                  " is not a shading model: " + known_models());
  }
}

glm::vec3 default_fur_color(const ShadeSettings& settings) {
  const glm::vec3 diffuse(settings.fur_diffuse_r, settings.fur_diffuse_g, settings.fur_diffuse_b);
  switch (settings.lighting_model) {
    case LightingModel::Marschner:
      return marschner_color_from_absorption({settings.sigma_a_R, settings.sigma_a_G, settings.sigma_a_B});
    case LightingModel::PhysicallyBased:
      return settings.use_melanin
                 ? color_from_absorption(absorption_from_melanin(settings.melanin, settings.melanin_redness),
                                         settings.roughness_azimuthal)
                 : diffuse;
    default: return diffuse;
  }
}

}  // namespace fur
