// The whole run is one undo step: in GIMP with its interface (under Xvfb),
// one Ctrl+Z after plug-in-fur gives back the image as it was.

#include <gtest/gtest.h>

#include <fstream>
#include <thread>

#include "fur_scenario.hpp"
#include "synthetic_scenes.hpp"
#include "virtual_display.hpp"

namespace fur::test {
namespace {

constexpr auto kLimit = std::chrono::seconds(180);

std::string undo_batch(const std::filesystem::path& photo, const ScratchDir& dir) {
  const std::string file = scheme_string(photo.string());
  const auto path = [&](const char* name) { return scheme_string(dir.file(name).string()); };
  return "(let* ((image (fur-test-load " + file + "))\n"
         "       (source (fur-test-source image)))\n"
         "  (gimp-message-set-handler CONSOLE)\n"
         "  (gimp-image-select-ellipse image CHANNEL-OP-REPLACE 20 24 88 80)\n"
         "  (gimp-display-new image)\n"
         "  (fur-test-export image source " + path("before.tif") + ")\n"
         "  (fur-test-fur image source \"\" " + scheme_string(kQuickSettings) + " -1 -1 -1 -1 TRUE)\n"
         "  (fur-test-report \"layers-with-fur\" (fur-test-layer-count image))\n"
         "  (fur-test-report \"channels-with-fur\" (fur-test-channel-count image))\n"
         "  (gimp-displays-flush)\n"
         "  (fur-test-report \"ready\" 1)\n"
         "  (fur-test-wait-for-file " + path("undone") + ")\n"
         "  (fur-test-report \"layers\" (fur-test-layer-count image))\n"
         "  (fur-test-report \"channels\" (fur-test-channel-count image))\n"
         "  (fur-test-report \"selection-empty\" (car (gimp-selection-is-empty image)))\n"
         "  (fur-test-export image source " + path("after.tif") + ")\n"
         "  (fur-test-done \"undo\"))";
}

bool wait_for_text(const std::filesystem::path& log, const std::string& text, Process& gimp) {
  const auto deadline = std::chrono::steady_clock::now() + kLimit;
  while (std::chrono::steady_clock::now() < deadline && gimp.running()) {
    if (file_text(log).find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return false;
}

// Ctrl+Z into the image window, as a user would press it. The window is
// found by the image's size in its title, which both GIMPs show ("...
// 1 layer) 128x128 – GIMP"; GIMP 3 names an image loaded by a script
// "[Untitled]", so the file's name is no help there).
ProgramRun press_undo(const Environment& display, int size, const ScratchDir& dir) {
  const std::string title = std::to_string(size) + "x" + std::to_string(size);
  const std::string script = "window=$(xdotool search --sync --name '" + title +
                             "' | head -n 1) && xdotool windowfocus --sync \"$window\" && "
                             "xdotool key --clearmodifiers ctrl+z";
  return run_program("sh", {"-c", script}, display, dir.file("xdotool.log"), std::chrono::seconds(30));
}

TEST(PluginUndo, OneUndoGivesBackTheOriginalImage) {
  ScratchDir dir;
  constexpr int kSize = 128;
  const Scene scene = render_diffuse(Shape::sphere, kSize, {-1, -0.5f, 0.6f}, 0.1f);
  const auto photo = dir.file("undo-photo.png");
  write_sample(photo, scene.rgb, SampleFormat::png8);

  VirtualDisplay display;
  Environment environment = gimp_profile().environment();
  environment["DISPLAY"] = display.name();
  std::vector<std::string> args{"--no-splash"};
  for (std::string& a : batch_arguments({undo_batch(photo, dir)})) args.push_back(std::move(a));
  const auto log = dir.file("gimp.log");
  Process gimp(gimp_version().gui, args, environment, log);

  ASSERT_TRUE(wait_for_text(log, "fur-test: ready=1", gimp)) << file_text(log);
  const ProgramRun undo = press_undo({{"DISPLAY", display.name()}}, kSize, dir);
  EXPECT_EQ(undo.exit_code, 0) << undo.output;
  std::ofstream(dir.file("undone")) << "go\n";
  EXPECT_EQ(gimp.wait(kLimit), 0);

  const GimpRun run = gimp_run_of(0, file_text(log));
  ASSERT_TRUE(run.has("done-undo")) << run.log;
  EXPECT_EQ(run.number("layers-with-fur"), 2);
  EXPECT_EQ(run.number("channels-with-fur"), 1);
  EXPECT_EQ(run.number("layers"), 1);
  EXPECT_EQ(run.number("channels"), 0);
  EXPECT_EQ(run.number("selection-empty"), 0);  // the step before the plug-in's is still there
  EXPECT_TRUE(read_exported_layer(dir.file("after.tif")).values ==
              read_exported_layer(dir.file("before.tif")).values);
}

}  // namespace
}  // namespace fur::test
