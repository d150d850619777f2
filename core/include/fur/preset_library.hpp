#pragma once
// Presets by name, the user's own presets, and settings strings (the GIMP
// plug-in's `settings` argument); resolve_settings.hpp puts them together.

#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fur/settings.hpp"

namespace fur {

// The names (file names without ".fur") of the presets in `folders`, sorted,
// each once; folders that do not exist are skipped.
std::vector<std::string> preset_names(std::span<const std::filesystem::path> folders);

// `name_or_path` as a preset file: an existing file as it is; otherwise a name
// (no folder part, ".fur" optional) looked up in `folders`, the first folder
// that has it winning. Throws fur::Error naming the installed presets when
// there is no such preset.
std::filesystem::path find_preset(std::string_view name_or_path,
                                  std::span<const std::filesystem::path> folders);

// The user's own presets, kept in `folder` (the plug-in's in the user's GIMP
// folder). A preset name is what a menu shows: not empty, at most 64
// characters, no folder separators, no leading dot; anything else throws
// fur::Error saying so.
//
// Writes `settings` as preset `name` (write_preset's text, so loading it back
// gives the same settings), creating the folder if needed and replacing a
// preset of that name; whole or not at all. Returns the file.
std::filesystem::path save_user_preset(const std::filesystem::path& folder, std::string_view name,
                                       const Settings& settings);
// Removes the user's preset `name` from `folder`; the shipped presets live
// elsewhere and cannot be removed this way. Throws fur::Error when there is
// no such user preset.
void delete_user_preset(const std::filesystem::path& folder, std::string_view name);

// Applies a settings string: `key=value` pairs in the preset syntax, separated
// by newlines or ';' (outside double quotes), '#' comments allowed. Throws
// SettingsError naming the pair at fault.
void apply_settings_string(std::string_view text, Settings& settings);

// The settings string that turns `base` into `edited`: `key=value` for every
// key but the file names whose value differs, ';'-separated, in the table's
// order ("" when none differs). What a dialog stores on top of its preset.
std::string settings_difference(const Settings& base, const Settings& edited);

}  // namespace fur
