// Installed presets by name, and the settings string.

#include "fur/preset_library.hpp"

#include <algorithm>
#include <fstream>
#include <system_error>

#include "common/trim.hpp"
#include "fur/atomic_file.hpp"
#include "fur/error.hpp"
#include "fur/preset.hpp"
#include "fur/settings_table.hpp"

namespace fur {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kExtension = ".fur";

bool is_file(const fs::path& path) {
  std::error_code error;
  return fs::is_regular_file(path, error);
}

std::string listed(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

std::string listed(std::span<const fs::path> folders) {
  std::string text;
  for (const fs::path& folder : folders) text += (text.empty() ? "" : ", ") + folder.string();
  return text;
}

// The pairs of a settings string: split at newlines and ';', comments cut,
// both only outside double quotes (a file name may hold either).
std::vector<std::string_view> settings_pairs(std::string_view text) {
  std::vector<std::string_view> pairs;
  bool quoted = false, comment = false;
  std::size_t start = 0;
  auto close = [&](std::size_t end) {
    std::string_view pair = trim(text.substr(start, end - start));
    if (!pair.empty()) pairs.push_back(pair);
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n' || (c == ';' && !quoted && !comment)) {
      if (!comment) close(i);
      start = i + 1;
      quoted = comment = false;
    } else if (comment) {
      continue;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == '#' && !quoted) {
      close(i);
      comment = true;
    }
  }
  if (!comment) close(text.size());
  return pairs;
}

}  // namespace

std::vector<std::string> preset_names(std::span<const fs::path> folders) {
  std::vector<std::string> names;
  for (const fs::path& folder : folders) {
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(folder, error)) {
      if (entry.path().extension() == kExtension && is_file(entry.path()))
        names.push_back(entry.path().stem().string());
    }
  }
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

fs::path find_preset(std::string_view name_or_path, std::span<const fs::path> folders) {
  const fs::path given{std::string(name_or_path)};
  if (is_file(given)) return given;
  if (!given.has_parent_path()) {
    const fs::path file_name = given.extension() == kExtension ? given : fs::path(given.string() + std::string(kExtension));
    for (const fs::path& folder : folders)
      if (is_file(folder / file_name)) return folder / file_name;
  }
  const std::vector<std::string> names = preset_names(folders);
  throw Error("unknown preset '" + given.string() + "': it is neither a preset file nor one of " +
              (names.empty() ? "the installed presets (none found in " + listed(folders) + ")"
                             : "the installed presets (" + listed(names) + ")"));
}

void apply_settings_string(std::string_view text, Settings& settings) {
  for (std::string_view pair : settings_pairs(text))
    apply_assignment(pair, "settings '" + std::string(pair) + "'", settings);
}

std::string settings_difference(const Settings& base, const Settings& edited) {
  std::string text;
  for (const SettingInfo& info : settings_table()) {
    if (info.type == SettingType::text) continue;
    const std::string value = format_setting(info, edited);
    if (value == format_setting(info, base)) continue;
    if (!text.empty()) text += ';';
    text += std::string(info.key) + '=' + value;
  }
  return text;
}

namespace {

fs::path user_preset_file(const fs::path& folder, std::string_view name) {
  const bool bad = name.empty() || name.size() > 64 || name.front() == '.' ||
                   name.find_first_of("/\\") != std::string_view::npos ||
                   std::any_of(name.begin(), name.end(), [](char c) { return static_cast<unsigned char>(c) < 32; });
  if (bad)
    throw Error("preset name '" + std::string(name) +
                "': give 1 to 64 characters, no '/' or '\\', not starting with '.'");
  return folder / (std::string(name) + std::string(kExtension));
}

}  // namespace

fs::path save_user_preset(const fs::path& folder, std::string_view name, const Settings& settings) {
  const fs::path file = user_preset_file(folder, name);
  std::error_code error;
  fs::create_directories(folder, error);
  if (error) throw Error("cannot create the preset folder " + folder.string() + ": " + error.message());
  AtomicFile out(file);
  {
    std::ofstream stream(out.path(), std::ios::binary);
    stream << write_preset(settings);
    if (!stream.flush()) throw Error("cannot write the preset " + file.string());
  }
  out.commit();
  return file;
}

void delete_user_preset(const fs::path& folder, std::string_view name) {
  const fs::path file = user_preset_file(folder, name);
  std::error_code error;
  if (!fs::remove(file, error) || error)
    throw Error("there is no preset '" + std::string(name) + "' of yours to delete in " + folder.string());
}

}  // namespace fur
