#pragma once
// The settings table: for every key its type, range and one-line description.
// The dialog's tooltips, `fur --help-settings` and the preset writer all come
// from this table; nothing restates it by hand.

#include <span>
#include <string>
#include <string_view>
#include <variant>

#include "fur/settings.hpp"

namespace fur {

enum class SettingType {
  number,   // a real number in [min, max]
  integer,  // a whole number in [min, max]
  toggle,   // 0 or 1
  choice,   // one of a listed set of whole numbers (an int, or an enum of them)
  text,     // a file name or prefix
};

// Where a setting lives in a Settings struct.
using SettingField = std::variant<float*, int*, bool*, LightingModel*, std::string*>;

struct SettingInfo {
  std::string_view key;
  std::string_view group;        // the stage it belongs to, as shown to users
  SettingType type;
  double min = 0.0, max = 0.0;   // number and integer
  std::span<const int> choices;  // choice
  std::span<const std::string_view> choice_labels;  // choice: a name for each, where they have one (dialogs show it)
  bool allows_auto = false;      // number: "auto" lets the stage decide (stored as NaN)
  bool from_thesis = true;       // false for keys added beyond appendix 7.2
  std::string_view unit;         // "relative", "degrees", ... or empty
  std::string_view description;
  SettingField (*field)(Settings&);

  SettingField field_of(Settings& s) const { return field(s); }
};

std::span<const SettingInfo> settings_table();

// nullptr when `key` is unknown.
const SettingInfo* find_setting(std::string_view key);

// The known key closest to `key` by edit distance, or "" when none is close.
std::string nearest_setting_key(std::string_view key);

// The value of `info` in `settings`, written as a preset would hold it.
std::string format_setting(const SettingInfo& info, const Settings& settings);

// Parses `text` and stores it; throws fur::Error with a message that says what
// is wrong with the value (the caller adds file, line and key).
void parse_setting(const SettingInfo& info, std::string_view text, Settings& settings);

// The range or choices of a setting, for help and error messages ("0 - 1", "0, 1").
std::string describe_range(const SettingInfo& info);

// The whole table as text for `fur --help-settings`.
std::string format_settings_table();

}  // namespace fur
