#pragma once
// The settings a host runs with, from what its user gave: the `fur`
// command's --preset and --set, the plug-in's `preset` and `settings`
// arguments, the dialog's stored choice. One function for every host, so
// that a preset means the same and a bad value reads the same everywhere.

#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "fur/settings.hpp"

namespace fur {

// Where the settings come from, applied in this order over the defaults.
struct SettingsSources {
  // A preset, blank for none (blanks around it are ignored). A preset file;
  // when `preset_folders` are given, also a preset's name looked up in them
  // (find_preset).
  std::string_view preset;
  std::span<const std::filesystem::path> preset_folders;
  // `key=value` pairs separated by ';' or newlines (apply_settings_string).
  std::string_view settings_string;
  // Single `key=value` assignments, each taken whole (a value may hold a
  // ';'), later winning; errors name one as `assignment_option` and the
  // assignment ("--set samples=x").
  std::span<const std::string> assignments;
  std::string_view assignment_option = "--set";
};

// The defaults, then the preset, the settings string and the assignments;
// validated. Throws fur::Error: "cannot read preset ..." for a preset file
// that is not there, "unknown preset ..." naming the installed ones for a
// name not in the folders, SettingsError for a bad line or pair.
Settings resolve_settings(const SettingsSources& sources);

}  // namespace fur
