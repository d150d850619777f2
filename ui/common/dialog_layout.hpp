#pragma once
// How the dialogs present the settings table: tabs the way a user thinks of
// the fur (not the pipeline's stages), a label for every key, the widget it
// gets and, for keys whose range is only a safety limit, the slider's range.
// The ranges, types and tooltips themselves come from the settings table.
// Host-free, so that a test can check every key has its place.

#include <optional>
#include <span>
#include <string_view>

#include "fur/settings.hpp"

namespace fur::ui {

enum class ControlKind {
  automatic,  // from the table: slider, check box or choice
  color,      // three keys (red, green, blue in [0, 1]) as one colour button
};

struct SettingControl {
  std::string_view key;    // for a colour: the red key; green and blue follow it in the table
  std::string_view label;  // with a mnemonic ("_Length")
  ControlKind kind = ControlKind::automatic;
  // The slider's range where the table's is only a limit (directions,
  // absorptions, the seed); the spin button still takes the table's. Empty
  // (min == max) means the table's range.
  double slider_min = 0.0, slider_max = 0.0;
};

struct DialogSection {
  std::string_view title;
  std::span<const SettingControl> controls;
  // The section applies to this lighting model only (none: to all); it is
  // greyed out while another is chosen.
  std::optional<LightingModel> lighting_model;
};

struct DialogTab {
  std::string_view title;  // with a mnemonic
  std::span<const DialogSection> sections;
};

// The fur dialog: every key of the settings table but the files and the glass.
std::span<const DialogTab> fur_dialog_tabs();

// The glass dialog: the glass keys and the shape recovery.
std::span<const DialogTab> glass_dialog_tabs();

}  // namespace fur::ui
