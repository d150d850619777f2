// GIMP 3's "Repeat" across sessions: an interactive run's values are saved
// in the profile by the config of the procedure's run and a run with last
// values in a later gimp-console takes them instead of its arguments, but
// not the maps: a channel of the last session is an item of an image that is
// gone, even when an item of the new image has the same ID. A non-interactive
// run takes only its own arguments and leaves the saved values as they were.

#include <gtest/gtest.h>

#include "fur_scenario.hpp"

namespace fur::test {
namespace {

constexpr int kSize = 64;
const Ellipse kSelection{8, 8, 48, 48};

std::filesystem::path last_values_file() { return gimp_profile().last_values3("plug-in-fur"); }

// A white image named `name` with its density channel black on the left
// half (the same items, and so the same IDs, in every new gimp-console) and
// the ellipse selected; runs plug-in-fur in `mode` with `arguments` after
// the drawables, then reports the counts and exports the top layer.
std::string fur_run(const std::string& name, const char* mode, const std::string& arguments,
                    const ScratchDir& dir) {
  return "(let* ((image (fur-test-plain-image " + scheme_string(name) + "))\n"
         "       (source (fur-test-top-layer image))\n"
         "       (density (fur-test-half-black-channel image)))\n"
         "  (fur-test-report \"density-" + name + "\" density)\n"
         "  (gimp-image-select-ellipse image CHANNEL-OP-REPLACE " +
         std::to_string(kSelection.x) + " " + std::to_string(kSelection.y) + " " +
         std::to_string(kSelection.width) + " " + std::to_string(kSelection.height) + ")\n"
         "  (plug-in-fur " + mode + " image (vector source) " + arguments + ")\n"
         "  (fur-test-report \"layers-" + name + "\" (fur-test-layer-count image))\n"
         "  (fur-test-report \"channels-" + name + "\" (fur-test-channel-count image))\n"
         "  (fur-test-export image (fur-test-top-layer image) " +
         scheme_string(dir.file(name + ".tif").string()) + ")\n"
         "  (fur-test-done " + scheme_string(name) + "))";
}

// The fraction of the selection's pixels (less what a strand reaches) left of
// the middle where the top layer has some alpha.
double left_cover(const ExportedLayer& layer) {
  const double reach = strand_reach(kSize);
  int inside = 0, covered = 0;
  for (int y = 0; y < layer.height; ++y)
    for (int x = 0; x < kSize / 2 - reach; ++x) {
      if (!kSelection.contains(x, y, -reach)) continue;
      ++inside;
      covered += layer.alpha(x, y) > 0.02f;
    }
  return inside ? double(covered) / inside : 0.0;
}

class PluginLastValuesAcrossSessions : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new ScratchDir;
    std::filesystem::remove(last_values_file());
    const std::string quick = scheme_string(kQuickSettings);
    first_ = new GimpRun(run_gimp_batch({
        fur_run("first", "RUN-INTERACTIVE", "\"\" " + quick + " density -1 -1 -1 TRUE", *dir_),
    }));
    saved_ = file_text(last_values_file());
    // "Repeat" with arguments that would fail the run if they were taken,
    // then non-interactive runs with good arguments and with an unknown preset.
    second_ = new GimpRun(run_gimp_batch({
        fur_run("repeat", "RUN-WITH-LAST-VALS", "\"no-such-preset\" \"samples=lots\" -1 -1 -1 -1 FALSE", *dir_),
        fur_run("noninteractive", "RUN-NONINTERACTIVE", "\"\" " + quick + " -1 -1 -1 -1 FALSE", *dir_),
        fur_run("bad-noninteractive", "RUN-NONINTERACTIVE", "\"no-such-preset\" " + quick + " -1 -1 -1 -1 TRUE",
                *dir_),
    }));
  }
  // The tests after these start from no saved values, as these did.
  static void TearDownTestSuite() {
    std::filesystem::remove(last_values_file());
    delete second_;
    delete first_;
    delete dir_;
  }
  static ScratchDir* dir_;
  static GimpRun* first_;
  static GimpRun* second_;
  static std::string saved_;
};

ScratchDir* PluginLastValuesAcrossSessions::dir_ = nullptr;
GimpRun* PluginLastValuesAcrossSessions::first_ = nullptr;
GimpRun* PluginLastValuesAcrossSessions::second_ = nullptr;
std::string PluginLastValuesAcrossSessions::saved_;

TEST_F(PluginLastValuesAcrossSessions, InteractiveRunSavesItsValuesInTheProfile) {
  ASSERT_TRUE(first_->has("done-first")) << first_->log;
  EXPECT_EQ(first_->number("layers-first"), 2);
  EXPECT_EQ(first_->number("channels-first"), 2);  // the density and the depth channel
  // Its own density channel: no fur where it is black.
  EXPECT_EQ(left_cover(read_exported_layer(dir_->file("first.tif"))), 0.0);
  EXPECT_NE(saved_.find("(settings \"" + kQuickSettings + "\")"), std::string::npos) << saved_;
  EXPECT_NE(saved_.find("(add-depth-channel yes)"), std::string::npos) << saved_;
  // The map is left out, and so is libgimp's warning that it cannot write an item.
  EXPECT_EQ(saved_.find("density-channel"), std::string::npos) << saved_;
  EXPECT_EQ(first_->log.find("couldn't serialize property"), std::string::npos) << first_->log;
}

TEST_F(PluginLastValuesAcrossSessions, RepeatInANewSessionTakesTheLastValuesButNotTheirMaps) {
  ASSERT_TRUE(first_->has("done-first")) << first_->log;
  ASSERT_TRUE(second_->has("done-repeat")) << second_->log;
  EXPECT_EQ(second_->number("density-repeat"), first_->number("density-first"));
  EXPECT_EQ(second_->number("layers-repeat"), 2);
  EXPECT_EQ(second_->number("channels-repeat"), 2);  // its density channel and the saved depth flag
  // The channel with the last session's ID is not the one chosen then: fur on the left half too.
  EXPECT_GT(left_cover(read_exported_layer(dir_->file("repeat.tif"))), 0.5);
}

TEST_F(PluginLastValuesAcrossSessions, NonInteractiveRunTakesOnlyItsArgumentsAndSavesNothing) {
  ASSERT_TRUE(second_->has("done-noninteractive")) << second_->log;
  EXPECT_EQ(second_->number("layers-noninteractive"), 2);
  EXPECT_EQ(second_->number("channels-noninteractive"), 1);  // its density channel, no depth channel
  EXPECT_FALSE(second_->has("done-bad-noninteractive"));
  EXPECT_TRUE(failed_with(second_->log, "plug-in-fur", "unknown preset 'no-such-preset'")) << second_->log;
  EXPECT_EQ(file_text(last_values_file()), saved_);
}

}  // namespace
}  // namespace fur::test
