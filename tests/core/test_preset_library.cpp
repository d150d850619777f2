// Presets by name, the plug-in's settings string, and resolve_settings for every host.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include "fur/error.hpp"
#include "fur/preset.hpp"
#include "fur/preset_library.hpp"
#include "fur/resolve_settings.hpp"

namespace fur {
namespace {

namespace fs = std::filesystem;

// Two preset folders, the first winning, cleaned up afterwards.
class PresetFolders : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("fur-presets-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                        "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(root_ / "user");
    fs::create_directories(root_ / "system");
    write(root_ / "user" / "cat.fur", "hair_length = 0.08\n");
    write(root_ / "system" / "cat.fur", "hair_length = 0.01\n");
    write(root_ / "system" / "bear.fur", "hair_density = 5000\n");
    write(root_ / "system" / "notes.txt", "not a preset\n");
    folders_ = {root_ / "user", root_ / "system", root_ / "missing"};
  }
  void TearDown() override { fs::remove_all(root_); }

  static void write(const fs::path& file, const char* text) { std::ofstream(file) << text; }

  fs::path root_;
  std::vector<fs::path> folders_;
};

TEST_F(PresetFolders, NamesEachPresetOnceSorted) {
  EXPECT_EQ(preset_names(folders_), (std::vector<std::string>{"bear", "cat"}));
}

TEST_F(PresetFolders, FindsANameInTheFirstFolderThatHasIt) {
  EXPECT_EQ(find_preset("cat", folders_), root_ / "user" / "cat.fur");
  EXPECT_EQ(find_preset("bear.fur", folders_), root_ / "system" / "bear.fur");
}

TEST_F(PresetFolders, TakesAnExistingFileAsItIs) {
  const fs::path file = root_ / "system" / "bear.fur";
  EXPECT_EQ(find_preset(file.string(), folders_), file);
}

TEST_F(PresetFolders, UnknownPresetNamesTheInstalledOnes) {
  try {
    find_preset("dog", folders_);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "unknown preset 'dog': it is neither a preset file nor one of the "
                           "installed presets (bear, cat)");
  }
}

TEST_F(PresetFolders, MissingFileIsUnknownToo) {
  EXPECT_THROW(find_preset((root_ / "nowhere" / "cat.fur").string(), folders_), Error);
}

TEST_F(PresetFolders, ResolveAppliesThePresetThenTheSettingsString) {
  const Settings s = resolve_settings(
      {.preset = " cat ", .preset_folders = folders_, .settings_string = "hair_density = 20000; samples=2"});
  EXPECT_FLOAT_EQ(s.grow.hair_length, 0.08f);
  EXPECT_FLOAT_EQ(s.grow.hair_density, 20000.0f);
  EXPECT_EQ(s.render.samples, 2);
}

// The fur command's way: a preset file (no folders, so no names) and --set
// values after it, each whole, the later winning.
TEST_F(PresetFolders, ResolveTakesAPresetFileAndAssignmentsInOrder) {
  const std::vector<std::string> sets{"samples=3", "mask=a;b.png", "samples=5"};
  const std::string file = (root_ / "system" / "bear.fur").string();
  const Settings s = resolve_settings({.preset = file, .assignments = sets});
  EXPECT_FLOAT_EQ(s.grow.hair_density, 5000.0f);
  EXPECT_EQ(s.render.samples, 5);
  EXPECT_EQ(s.input.mask, "a;b.png");
}

TEST_F(PresetFolders, WithoutFoldersAMissingPresetIsAMissingFile) {
  try {
    resolve_settings({.preset = "cat"});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "cannot read preset 'cat': no such file");
  }
}

TEST(ResolveSettings, ABadAssignmentIsNamedByItsOption) {
  const std::vector<std::string> sets{"samples=lots"};
  try {
    resolve_settings({.settings_string = "samples=2", .assignments = sets});
    FAIL() << "no error";
  } catch (const SettingsError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("--set samples=lots: 'samples': ", 0), 0u) << e.what();
  }
}

TEST_F(PresetFolders, EmptyPresetAndStringGiveTheDefaults) {
  const Settings s = resolve_settings({.preset_folders = folders_});
  EXPECT_FLOAT_EQ(s.grow.hair_length, Settings{}.grow.hair_length);
}

// Save as preset, then load it back: the same settings, every key.
TEST_F(PresetFolders, SavedUserPresetLoadsBackAsTheSameSettings) {
  Settings mine;
  apply_settings_string("hair_length=0.07; melanin=0.2; lighting_model=2; intensity=3; output_prefix=\"a b\"", mine);
  const fs::path saved = save_user_preset(root_ / "new" / "folder", "My long fur", mine);
  EXPECT_EQ(saved, root_ / "new" / "folder" / "My long fur.fur");
  std::vector<fs::path> folders{root_ / "new" / "folder"};
  EXPECT_EQ(preset_names(folders), std::vector<std::string>{"My long fur"});
  const Settings loaded = resolve_settings({.preset = "My long fur", .preset_folders = folders});
  EXPECT_EQ(write_preset(loaded), write_preset(mine));
  EXPECT_FLOAT_EQ(loaded.grow.hair_length, 0.07f);
  // Saving again under the name replaces it.
  mine.grow.hair_length = 0.01f;
  save_user_preset(root_ / "new" / "folder", "My long fur", mine);
  EXPECT_FLOAT_EQ(resolve_settings({.preset = "My long fur", .preset_folders = folders}).grow.hair_length, 0.01f);
}

TEST_F(PresetFolders, DeletesOnlyTheUsersOwnPresets) {
  delete_user_preset(root_ / "user", "cat");
  EXPECT_FALSE(fs::exists(root_ / "user" / "cat.fur"));
  EXPECT_TRUE(fs::exists(root_ / "system" / "cat.fur"));  // the shipped one stays
  EXPECT_THROW(delete_user_preset(root_ / "user", "cat"), Error);
  EXPECT_THROW(delete_user_preset(root_ / "user", "bear"), Error);  // not the user's
}

TEST_F(PresetFolders, PresetNamesCannotLeaveTheFolder) {
  for (const char* bad : {"", "../escape", "a/b", ".hidden", "back\\slash"})
    EXPECT_THROW(save_user_preset(root_ / "user", bad, Settings{}), Error) << bad;
  EXPECT_THROW(save_user_preset(root_ / "user", std::string(65, 'x'), Settings{}), Error);
  EXPECT_FALSE(fs::exists(root_ / "escape.fur"));
}

TEST(SettingsString, PairsSplitAtSemicolonsAndNewlinesLaterWins) {
  Settings s;
  apply_settings_string("samples=2;samples = 3\n fur_opacity=0.25 ;\n\n", s);
  EXPECT_EQ(s.render.samples, 3);
  EXPECT_FLOAT_EQ(s.grow.fur_opacity, 0.25f);
}

TEST(SettingsString, QuotesKeepSemicolonsAndHashes) {
  Settings s;
  apply_settings_string("mask = \"a;b#c.png\"; samples=5", s);
  EXPECT_EQ(s.input.mask, "a;b#c.png");
  EXPECT_EQ(s.render.samples, 5);
}

TEST(SettingsString, CommentsRunToTheEndOfTheLine) {
  Settings s;
  apply_settings_string("samples=6 # more; samples=7\nfur_opacity=0.3", s);
  EXPECT_EQ(s.render.samples, 6);
  EXPECT_FLOAT_EQ(s.grow.fur_opacity, 0.3f);
}

TEST(SettingsString, BadPairIsNamedWithItsKey) {
  Settings s;
  try {
    apply_settings_string("samples=2; hair_densty=100", s);
    FAIL() << "no error";
  } catch (const SettingsError& e) {
    EXPECT_EQ(e.key(), "hair_densty");
    EXPECT_STREQ(e.what(), "settings 'hair_densty=100': 'hair_densty': unknown key (did you mean "
                           "'hair_density'?)");
  }
}

TEST(SettingsString, PairWithoutEqualsIsAnError) {
  Settings s;
  EXPECT_THROW(apply_settings_string("samples", s), SettingsError);
}

TEST(SettingsString, ResolveValidatesTheResult) {
  EXPECT_THROW(resolve_settings({.settings_string = "g_x=0; g_y=0; g_z=0"}), Error);
}

TEST(SettingsDifference, NamesOnlyTheChangedKeysInTableOrder) {
  Settings base, edited;
  EXPECT_EQ(settings_difference(base, edited), "");
  edited.grow.hair_length = 0.05f;
  edited.render.samples = 4;
  edited.light.intensity = 2.0f;  // auto in the base
  edited.input.mask = "ignored.png";
  EXPECT_EQ(settings_difference(base, edited), "intensity=2;hair_length=0.05;samples=4");
  edited.light.intensity = base.light.intensity;  // NaN again: auto equals auto
  EXPECT_EQ(settings_difference(base, edited), "hair_length=0.05;samples=4");
}

TEST(SettingsDifference, AppliedToTheBaseGivesTheEditedSettings) {
  Settings base;
  base.shade.lighting_model = LightingModel::PhysicallyBased;
  base.grow.curl = 0.2f;
  Settings edited = base;
  edited.shade.melanin = 0.123456f;
  edited.grow.curl = 0.0f;
  edited.depth.l_hmax = 0.8f;
  edited.shade.use_melanin = false;
  Settings applied = base;
  apply_settings_string(settings_difference(base, edited), applied);
  EXPECT_EQ(settings_difference(edited, applied), "");
  EXPECT_EQ(applied.shade.melanin, edited.shade.melanin);
}

}  // namespace
}  // namespace fur
