// The one way from what a host was given (preset, settings string, single
// values) to the Settings it runs with.

#include "fur/resolve_settings.hpp"

#include "common/trim.hpp"
#include "fur/preset.hpp"
#include "fur/preset_library.hpp"

namespace fur {

Settings resolve_settings(const SettingsSources& sources) {
  Settings settings;
  const std::string_view preset = trim(sources.preset);
  if (!preset.empty()) {
    // Without folders there are no names to look up: the preset is a file,
    // and a missing one is reported as such.
    const std::filesystem::path file =
        sources.preset_folders.empty() ? std::filesystem::path(preset) : find_preset(preset, sources.preset_folders);
    apply_preset_file(file, settings);
  }
  apply_settings_string(sources.settings_string, settings);
  for (const std::string& assignment : sources.assignments)
    apply_assignment(assignment, std::string(sources.assignment_option) + " " + assignment, settings);
  validate_settings(settings);
  return settings;
}

}  // namespace fur
