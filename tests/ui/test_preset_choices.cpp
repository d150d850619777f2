// The preset menu's model: installed and user presets by name, the user's
// marked, Save as and Delete only where they belong, with real files.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "fur/error.hpp"
#include "fur/preset_library.hpp"
#include "fur/resolve_settings.hpp"
#include "preset_choices.hpp"
#include "preset_folders_test.hpp"

namespace fur::ui {
namespace {

namespace fs = std::filesystem;

class PresetChoicesTest : public PresetFoldersTest {
 protected:
  void SetUp() override {
    PresetFoldersTest::SetUp();
    fur::Settings settings;
    settings.grow.hair_length = 0.05f;
    fur::save_user_preset(installed(), "otter", settings);
    fur::save_user_preset(installed(), "black-mink", settings);
    fur::save_user_preset(user(), "mine", settings);
  }
};

TEST_F(PresetChoicesTest, DefaultsFirstThenEveryPresetByNameTheUsersMarked) {
  const PresetChoices choices(places(), "");
  EXPECT_EQ(choices.entries(), (std::vector<std::string>{"Defaults", "black-mink", "mine (yours)", "otter"}));
  EXPECT_EQ(choices.chosen_index(), 0);
  EXPECT_FALSE(choices.can_delete());
  EXPECT_EQ(choices.suggested_name(), "my fur");
}

TEST_F(PresetChoicesTest, OpensOnTheChosenPresetOrDefaultsForAnUnknownOne) {
  EXPECT_EQ(PresetChoices(places(), "otter").chosen_index(), 3);
  const PresetChoices by_path(places(), (installed() / "otter.fur").string());
  EXPECT_EQ(by_path.chosen_index(), 0);
  EXPECT_EQ(by_path.chosen(), "");
}

TEST_F(PresetChoicesTest, OnlyTheUsersOwnCanBeDeleted) {
  PresetChoices choices(places(), "");
  EXPECT_EQ(choices.pick(1), "black-mink");
  EXPECT_FALSE(choices.can_delete());
  EXPECT_EQ(choices.suggested_name(), "black-mink");
  EXPECT_EQ(choices.pick(2), "mine");
  EXPECT_TRUE(choices.can_delete());
  EXPECT_EQ(choices.pick(0), "");
}

TEST_F(PresetChoicesTest, SaveAsWritesTheUsersPresetAndChoosesIt) {
  PresetChoices choices(places(), "otter");
  fur::Settings settings;
  settings.grow.hair_length = 0.07f;
  choices.save_as("long", settings);
  EXPECT_TRUE(fs::is_regular_file(user() / "long.fur"));
  EXPECT_EQ(choices.chosen(), "long");
  EXPECT_EQ(choices.entries()[static_cast<std::size_t>(choices.chosen_index())], "long (yours)");
  EXPECT_TRUE(choices.can_delete());
  EXPECT_FLOAT_EQ(fur::resolve_settings({.preset = "long", .preset_folders = places().folders}).grow.hair_length, 0.07f);
  EXPECT_THROW(choices.save_as("../outside", settings), fur::Error);
  EXPECT_EQ(choices.chosen(), "long");
}

TEST_F(PresetChoicesTest, DeleteRemovesTheFileAndShowsDefaults) {
  PresetChoices choices(places(), "mine");
  choices.remove();
  EXPECT_FALSE(fs::exists(user() / "mine.fur"));
  EXPECT_EQ(choices.chosen_index(), 0);
  EXPECT_EQ(choices.entries(), (std::vector<std::string>{"Defaults", "black-mink", "otter"}));
  choices.pick(1);
  EXPECT_THROW(choices.remove(), fur::Error);  // an installed preset stays
  EXPECT_TRUE(fs::exists(installed() / "black-mink.fur"));
}

}  // namespace
}  // namespace fur::ui
