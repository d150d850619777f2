// The dialogs show every setting a user can change, once, with the widget
// and range the settings table gives it.

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>

#include "dialog_layout.hpp"
#include "fur/settings_table.hpp"

namespace fur::ui {
namespace {

// Every key a dialog's tabs show, a colour counting for its three keys.
std::map<std::string, int> shown_keys(std::span<const DialogTab> tabs) {
  std::map<std::string, int> shown;
  for (const DialogTab& tab : tabs)
    for (const DialogSection& section : tab.sections)
      for (const SettingControl& control : section.controls) {
        if (control.kind != ControlKind::color) {
          ++shown[std::string(control.key)];
          continue;
        }
        const std::string prefix(control.key.substr(0, control.key.size() - 1));
        for (const char* c : {"r", "g", "b"}) ++shown[prefix + c];
      }
  return shown;
}

std::set<std::string> keys_of_groups(std::initializer_list<std::string_view> groups, bool inside) {
  std::set<std::string> keys;
  for (const SettingInfo& info : settings_table()) {
    const bool in = std::find(groups.begin(), groups.end(), info.group) != groups.end();
    if (in == inside) keys.insert(std::string(info.key));
  }
  return keys;
}

void expect_shown_once(const std::map<std::string, int>& shown, const std::set<std::string>& expected) {
  for (const std::string& key : expected) {
    const auto found = shown.find(key);
    EXPECT_TRUE(found != shown.end() && found->second == 1) << key << " is not shown exactly once";
  }
  for (const auto& [key, count] : shown) EXPECT_TRUE(expected.count(key)) << key << " does not belong";
}

TEST(DialogLayout, FurDialogShowsEveryKeyButTheFilesAndTheGlassOnce) {
  expect_shown_once(shown_keys(fur_dialog_tabs()), keys_of_groups({"Files", "Glass"}, false));
}

TEST(DialogLayout, GlassDialogShowsTheGlassAndTheShapeRecovery) {
  expect_shown_once(shown_keys(glass_dialog_tabs()), keys_of_groups({"Glass", "Depth recovery"}, true));
}

TEST(DialogLayout, ControlsFitTheirSettings) {
  for (auto tabs : {fur_dialog_tabs(), glass_dialog_tabs()})
    for (const DialogTab& tab : tabs)
      for (const DialogSection& section : tab.sections)
        for (const SettingControl& c : section.controls) {
          const SettingInfo* info = find_setting(c.key);
          ASSERT_NE(info, nullptr) << c.key;
          EXPECT_FALSE(c.label.empty()) << c.key;
          if (c.kind == ControlKind::color) {
            ASSERT_TRUE(c.key.ends_with("_r")) << c.key;
            const std::string prefix(c.key.substr(0, c.key.size() - 1));
            for (const char* component : {"r", "g", "b"}) {
              const SettingInfo* part = find_setting(prefix + component);
              ASSERT_NE(part, nullptr) << prefix << component;
              EXPECT_EQ(part->type, SettingType::number);
              EXPECT_EQ(part->min, 0.0);
              EXPECT_EQ(part->max, 1.0);
            }
          }
          if (c.slider_max > c.slider_min) {
            EXPECT_TRUE(info->type == SettingType::number || info->type == SettingType::integer) << c.key;
            EXPECT_GE(c.slider_min, info->min) << c.key;
            EXPECT_LE(c.slider_max, info->max) << c.key;
          }
        }
}

// A section for one lighting model exists for each model the table offers.
TEST(DialogLayout, EveryLightingModelHasItsSection) {
  std::set<int> sections;
  for (const DialogTab& tab : fur_dialog_tabs())
    for (const DialogSection& section : tab.sections)
      if (section.lighting_model) sections.insert(static_cast<int>(*section.lighting_model));
  const SettingInfo* model = find_setting("lighting_model");
  ASSERT_NE(model, nullptr);
  EXPECT_EQ(sections, std::set<int>(model->choices.begin(), model->choices.end()));
  // The menu shows the table's labels: one for each model.
  ASSERT_EQ(model->choice_labels.size(), model->choices.size());
  for (std::string_view label : model->choice_labels) EXPECT_FALSE(label.empty());
}

// Alt+letter reaches one widget: the mnemonics of the tab titles and the
// controls of a dialog differ (GTK would cycle between equal ones), and none
// takes the letters of the dialog's own buttons and rows (Reset, Cancel, OK,
// Help, Preview, Preset, View, Maps).
TEST(DialogLayout, MnemonicsAreUnique) {
  for (auto tabs : {fur_dialog_tabs(), glass_dialog_tabs()}) {
    std::set<char> used{'r', 'c', 'o', 'h', 'p', 's', 'v', 'm'};
    const auto take = [&](std::string_view label) {
      const std::size_t underscore = label.find('_');
      if (underscore == std::string_view::npos || underscore + 1 >= label.size()) return;
      const char letter = static_cast<char>(std::tolower(label[underscore + 1]));
      EXPECT_TRUE(used.insert(letter).second) << "'" << label << "' repeats the mnemonic " << letter;
    };
    for (const DialogTab& tab : tabs) {
      take(tab.title);
      for (const DialogSection& section : tab.sections)
        for (const SettingControl& c : section.controls) take(c.label);
    }
  }
}

}  // namespace
}  // namespace fur::ui
