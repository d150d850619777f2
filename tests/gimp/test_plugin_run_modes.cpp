// Run modes: "Repeat" (with-last-values) and interactive runs take the values
// of the last interactive run (in gimp-console, which has no display for the
// dialog, an interactive run takes them as they are; test_plugin_dialog drives
// the dialog); non-interactive runs take only their arguments.

#include <gtest/gtest.h>

#include "fur_scenario.hpp"

namespace fur::test {
namespace {

// Stores last values with the quick settings and the depth channel on, then
// runs plug-in-fur in `mode` with `preset` and `settings`, the depth channel off.
std::string run_in_mode(const char* mode, const char* name, const std::string& preset,
                        const std::string& settings) {
  return "(let* ((image (fur-test-plain-image " + scheme_string(name) + "))\n"
         "       (layer (car (gimp-image-get-active-layer image)))\n"
         "       (stored (fur-test-last-values \"\" " + scheme_string(kQuickSettings) + " 1)))\n"
         "  (fur-test-store-last-values stored)\n"
         "  (gimp-image-select-ellipse image CHANNEL-OP-REPLACE 8 8 48 48)\n"
         "  (plug-in-fur " + mode + " image layer " + scheme_string(preset) + " " + scheme_string(settings) +
         " -1 -1 -1 -1 FALSE)\n"
         "  (fur-test-report \"layers-" + name + "\" (car (gimp-image-get-layers image)))\n"
         "  (fur-test-report \"channels-" + name + "\" (car (gimp-image-get-channels image)))\n"
         "  (fur-test-report \"kept-" + name + "\" (if (equal? stored (fur-test-stored-last-values)) 1 0))\n"
         "  (fur-test-done " + scheme_string(name) + "))";
}

class PluginRunModes : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // Arguments that would fail the run if they were taken.
    const std::string bad_preset = "no-such-preset", bad_settings = "samples=lots";
    run_ = new GimpRun(run_gimp_batch({
        run_in_mode("RUN-WITH-LAST-VALS", "repeat", bad_preset, bad_settings),
        run_in_mode("RUN-INTERACTIVE", "interactive", bad_preset, bad_settings),
        run_in_mode("RUN-NONINTERACTIVE", "noninteractive", "", kQuickSettings),
    }));
  }
  static void TearDownTestSuite() { delete run_; }
  static GimpRun* run_;
};

GimpRun* PluginRunModes::run_ = nullptr;

TEST_F(PluginRunModes, RepeatTakesTheLastValuesNotItsArguments) {
  ASSERT_TRUE(run_->has("done-repeat")) << run_->log;
  EXPECT_EQ(run_->number("layers-repeat"), 2);
  EXPECT_EQ(run_->number("channels-repeat"), 1);  // the stored depth-channel flag
  EXPECT_EQ(run_->number("kept-repeat"), 1);
}

TEST_F(PluginRunModes, InteractiveRunWithoutADisplayTakesAndKeepsTheLastValues) {
  ASSERT_TRUE(run_->has("done-interactive")) << run_->log;
  EXPECT_EQ(run_->number("layers-interactive"), 2);
  EXPECT_EQ(run_->number("channels-interactive"), 1);
  EXPECT_EQ(run_->number("kept-interactive"), 1);
}

TEST_F(PluginRunModes, NonInteractiveTakesOnlyItsArgumentsAndStoresNothing) {
  ASSERT_TRUE(run_->has("done-noninteractive")) << run_->log;
  EXPECT_EQ(run_->number("layers-noninteractive"), 2);
  EXPECT_EQ(run_->number("channels-noninteractive"), 0);  // its own depth-channel argument
  EXPECT_EQ(run_->number("kept-noninteractive"), 1);
}

}  // namespace
}  // namespace fur::test
