#include "dialog_model.hpp"

#include "fur/error.hpp"
#include "fur/preset.hpp"
#include "fur/preset_library.hpp"
#include "fur/resolve_settings.hpp"

namespace fur::ui {

DialogValues opening_values(std::string_view preset, std::string_view settings_string,
                            std::span<const std::filesystem::path> folders) {
  DialogValues values;
  try {
    values.settings = fur::resolve_settings({.preset = preset, .preset_folders = folders, .settings_string = settings_string});
    values.preset = std::string(preset);
  } catch (const fur::Error&) {
  }
  return values;
}

StoredChoice stored_choice(const DialogValues& values, std::span<const std::filesystem::path> folders) {
  const fur::Settings base = fur::resolve_settings({.preset = values.preset, .preset_folders = folders});
  return {values.preset, fur::settings_difference(base, values.settings)};
}

DialogModel::DialogModel(DialogValues& values, PresetPlaces places)
    : values_(values), presets_(std::move(places), values.preset) {}

std::optional<std::string> DialogModel::pick_preset(int index) {
  const std::string& name = presets_.pick(index);
  try {
    values_.settings = fur::resolve_settings({.preset = name, .preset_folders = presets_.places().folders});
  } catch (const fur::Error& e) {
    return std::string("Fur could not load the preset: ") + e.what();
  }
  return std::nullopt;
}

std::optional<std::string> DialogModel::save_preset(const std::string& name) {
  try {
    presets_.save_as(name, values_.settings);
  } catch (const fur::Error& e) {
    return std::string("Fur could not save the preset: ") + e.what();
  }
  return std::nullopt;
}

std::optional<std::string> DialogModel::delete_preset() {
  try {
    presets_.remove();
  } catch (const fur::Error& e) {
    return std::string("Fur could not delete the preset: ") + e.what();
  }
  return std::nullopt;
}

void DialogModel::reset() {
  values_.settings = fur::Settings{};
  presets_.show_chosen("");
}

std::optional<std::string> DialogModel::accept() {
  try {
    fur::validate_settings(values_.settings);
  } catch (const fur::Error& e) {
    return std::string(e.what());
  }
  values_.preset = presets_.chosen();
  return std::nullopt;
}

}  // namespace fur::ui
