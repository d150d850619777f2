// The dialogs in GIMP with its interface (under Xvfb), as a user meets
// them: Filters > Render > Fur... (and Glass...) opens the dialog, whose live
// preview shows the fur (the glass) over the photo; switching the preview off
// shows the photo without it. The tests then pick a preset (fur), type a new
// value for a setting, press OK and find the new layer, rendered with that
// value, and the preset and the value among the stored last values. The screenshots are kept as
// plugin_dialog.png and glass_dialog.png in the test's working folder, to be
// looked at.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <memory>
#include <thread>

#include "fur_scenario.hpp"
#include "synthetic_scenes.hpp"
#include "virtual_display.hpp"

namespace fur::test {
namespace {

using namespace std::chrono_literals;
constexpr auto kLimit = std::chrono::seconds(240);
constexpr int kSize = 256;
const Ellipse kSelection{64, 64, 128, 112};
// The default density, so that the screenshot shows fur as users get it;
// fewer samples and lights keep OK's render short.
const std::string kDialogSettings = "samples=2; light_count=8; shadowmap_resolution=256";

// Opens `image` from `photo`, selects the ellipse, stores `settings` as
// `procedure`'s last values, shows the image, runs `procedure` interactively,
// then reports the top layer (exported as top.tif) and the stored settings.
std::string dialog_batch(const std::filesystem::path& photo, const char* procedure,
                         const std::string& settings, const ScratchDir& dir) {
  const std::string file = scheme_string(photo.string());
  const std::string name = scheme_string(procedure);
  const std::string extra = std::string(procedure) == "plug-in-fur" ? " -1 -1 -1 -1 FALSE" : "";
  const std::string stored = std::string(procedure) == "plug-in-fur"
                                 ? "(fur-test-last-values \"\" " + scheme_string(settings) + " 0)"
                                 : "(reverse (list-tail (reverse (fur-test-last-values \"\" " + scheme_string(settings) +
                                       " 0)) 4))";  // no depth flag
  return "(let* ((image (car (gimp-file-load RUN-NONINTERACTIVE " + file + " " + file + ")))\n"
         "       (source (car (gimp-image-get-active-layer image)))\n"
         "       (bytes " + stored + "))\n"
         "  (gimp-message-set-handler CONSOLE)\n"
         "  (gimp-procedural-db-set-data " + name + " (length bytes) (list->vector bytes))\n"
         "  (gimp-image-select-ellipse image CHANNEL-OP-REPLACE " +
         std::to_string(kSelection.x) + " " + std::to_string(kSelection.y) + " " +
         std::to_string(kSelection.width) + " " + std::to_string(kSelection.height) + ")\n"
         "  (gimp-display-new image)\n"
         "  (fur-test-report \"ready\" 1)\n"
         "  (" + procedure + " RUN-INTERACTIVE image source \"\" \"\"" + extra + ")\n"
         "  (let ((top (aref (cadr (gimp-image-get-layers image)) 0)))\n"
         "    (fur-test-report \"layers\" (car (gimp-image-get-layers image)))\n"
         "    (fur-test-report \"top-name\" (car (gimp-item-get-name top)))\n"
         "    (fur-test-export image top " + scheme_string(dir.file("top.tif").string()) + "))\n"
         "  (fur-test-report \"stored-preset\" (fur-test-stored-preset " + name + "))\n"
         "  (fur-test-report \"stored-settings\" (fur-test-stored-settings " + name + "))\n"
         "  (fur-test-done \"dialog\"))";
}
bool wait_for_text(const std::filesystem::path& log, const std::string& text, Process& gimp) {
  const auto deadline = std::chrono::steady_clock::now() + kLimit;
  while (std::chrono::steady_clock::now() < deadline && gimp.running()) {
    if (file_text(log).find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(100ms);
  }
  return false;
}

// The user at the keyboard and the screen of the virtual display.
class Desk {
 public:
  Desk(const std::string& display, const ScratchDir& dir) : env_{{"DISPLAY", display}}, dir_(dir) {}

  std::string find_window(const std::string& title) {
    const ProgramRun found = run_program(
        "sh", {"-c", "xdotool search --sync --name '^" + title + "$' | head -n 1"}, env_,
        dir_.file("xdotool.log"), std::chrono::seconds(60));
    std::string id = found.output;
    while (!id.empty() && (id.back() == '\n' || id.back() == '\r')) id.pop_back();
    return id;
  }

  // `keys` pressed in the window, one after the other (xdotool key names).
  bool press(const std::string& window, const std::string& keys) {
    return run_program("sh", {"-c", "xdotool windowfocus --sync " + window + " && xdotool key --clearmodifiers " + keys},
                       env_, dir_.file("xdotool.log"), std::chrono::seconds(30)).exit_code == 0;
  }
  bool type(const std::string& window, const std::string& text) {
    return run_program("sh", {"-c", "xdotool windowfocus --sync " + window + " && xdotool type --delay 50 " + text},
                       env_, dir_.file("xdotool.log"), std::chrono::seconds(30)).exit_code == 0;
  }

  ExportedLayer screenshot(const std::string& window, const std::string& name) {
    const auto file = dir_.file(name);
    run_program("import", {"-window", window, file.string()}, env_, dir_.file("import.log"),
                std::chrono::seconds(30));
    return std::filesystem::exists(file) ? read_exported_layer(file) : ExportedLayer{};
  }

  // Screenshots until two in a row, a second apart, are the same (the
  // preview has finished refining), at most `limit`.
  ExportedLayer settled(const std::string& window, const std::string& name, std::chrono::seconds limit) {
    ExportedLayer last = screenshot(window, name);
    const auto deadline = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(1s);
      ExportedLayer now = screenshot(window, name);
      if (!now.values.empty() && now.values == last.values) return now;
      last = std::move(now);
    }
    return last;
  }

 private:
  Environment env_;
  const ScratchDir& dir_;
};

// Pixels whose colour differs by more than a tenth of the range.
int differing_pixels(const ExportedLayer& a, const ExportedLayer& b) {
  if (a.width != b.width || a.height != b.height || a.values.empty()) return -1;
  int count = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      float difference = 0;
      for (int c = 0; c < 3; ++c) difference += std::fabs(a.value(x, y, c) - b.value(x, y, c));
      count += difference > 0.3f;
    }
  return count;
}

// The farthest a pixel with fur is from the selection, growing it pixel by pixel.
int fur_reach(const ExportedLayer& fur) {
  int reach = 0;
  for (int y = 0; y < fur.height; ++y)
    for (int x = 0; x < fur.width; ++x) {
      if (fur.alpha(x, y) < 0.05f) continue;
      int margin = 0;
      while (margin < kSize && !kSelection.contains(x, y, margin)) ++margin;
      reach = std::max(reach, margin);
    }
  return reach;
}

// GIMP with its interface on a display of its own, running `procedure`
// interactively on a shaded ball, and the dialog's window.
class OpenDialog {
 public:
  OpenDialog(const char* procedure, const char* title, const std::string& settings) {
    const Scene scene = render_diffuse(Shape::sphere, kSize, {-1, -0.5f, 0.6f}, 0.1f);
    const auto photo = dir_.file("dialog-photo.png");
    write_sample(photo, scene.rgb, SampleFormat::png8);
    Environment environment = gimp_profile().environment();
    environment["DISPLAY"] = display_.name();
    std::vector<std::string> args{"--no-splash"};
    for (std::string& a : batch_arguments({dialog_batch(photo, procedure, settings, dir_)}))
      args.push_back(std::move(a));
    gimp_ = std::make_unique<Process>("gimp-2.10", args, environment, log());
    desk_ = std::make_unique<Desk>(display_.name(), dir_);
    if (wait_for_text(log(), "fur-test: ready=1", *gimp_)) window_ = desk_->find_window(title);
  }

  std::filesystem::path log() const { return dir_.file("gimp.log"); }
  const std::string& window() const { return window_; }
  Desk& desk() { return *desk_; }
  const ScratchDir& dir() const { return dir_; }

  // The preview refined, kept as `artefact`, against the preview switched off.
  int preview_difference(const char* artefact) {
    const ExportedLayer with = desk_->settled(window_, "with.png", 90s);
    if (with.values.empty()) return -1;
    std::filesystem::copy_file(dir_.file("with.png"), std::filesystem::absolute(artefact),
                               std::filesystem::copy_options::overwrite_existing);
    desk_->press(window_, "alt+p");  // "Preview"
    const ExportedLayer without = desk_->settled(window_, "without.png", 30s);
    desk_->press(window_, "alt+p");
    return differing_pixels(with, without);
  }

  // Picks the preset menu's next entry (Alt+S, Down: the first shipped
  // preset after "Defaults").
  bool next_preset() {
    const bool picked = desk_->press(window_, "alt+s Down");
    std::this_thread::sleep_for(1s);
    return picked;
  }

  // Types `value` into the slider that `mnemonic` reaches, then presses OK
  // and waits for the batch to go on to its end.
  GimpRun set_and_accept(const std::string& mnemonic, const std::string& value) {
    const bool typed = desk_->press(window_, mnemonic + " ctrl+a") && desk_->type(window_, value) &&
                       desk_->press(window_, "Tab");
    std::this_thread::sleep_for(1s);
    const bool accepted = typed && desk_->press(window_, "alt+o");
    const bool done = accepted && wait_for_text(log(), "fur-test: done-dialog=1", *gimp_);
    const int exit_code = done ? gimp_->wait(kLimit) : -1;
    return gimp_run_of(exit_code, file_text(log()));
  }

 private:
  ScratchDir dir_;
  VirtualDisplay display_;
  std::unique_ptr<Process> gimp_;
  std::unique_ptr<Desk> desk_;
  std::string window_;
};

TEST(PluginDialog, PreviewShowsFurAndOkRendersThePresetWithTheChangedSetting) {
  OpenDialog dialog("plug-in-fur", "Fur", kDialogSettings);
  ASSERT_FALSE(dialog.window().empty()) << "no dialog \"Fur\" appeared\n" << file_text(dialog.log());
  // The fur covers about a third of the 256x256 preview; the status text
  // that changes with it is a few hundred pixels.
  EXPECT_GT(dialog.preview_difference("plugin_dialog.png"), 5000) << "the preview shows no fur";

  // The first shipped preset (black-mink, in name order), then Alt+L
  // reaches "Length" on the first page.
  ASSERT_TRUE(dialog.next_preset());
  const GimpRun run = dialog.set_and_accept("alt+l", "0.08");
  ASSERT_TRUE(run.has("done-dialog")) << run.log;
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.number("layers"), 2);
  EXPECT_EQ(run.fact("top-name"), "Fur");
  // Kept as the preset and what differs from it: the preset replaced the
  // settings the dialog opened with.
  EXPECT_EQ(run.fact("stored-preset"), "black-mink");
  EXPECT_EQ(run.fact("stored-settings"), "hair_length=0.08");
  // Strands of 0.08 x 256 = 20 pixels hang well past where the default
  // 0.03 (8 pixels) reaches.
  EXPECT_GT(fur_reach(read_exported_layer(dialog.dir().file("top.tif"))), 12);
}

TEST(PluginDialog, GlassPreviewShowsGlassAndOkRendersTheChangedSetting) {
  OpenDialog dialog("plug-in-fur-glass", "Glass", "");
  ASSERT_FALSE(dialog.window().empty()) << "no dialog \"Glass\" appeared\n" << file_text(dialog.log());
  EXPECT_GT(dialog.preview_difference("glass_dialog.png"), 2000) << "the preview shows no glass";

  // Alt+T reaches "Refraction" on the first page.
  const GimpRun run = dialog.set_and_accept("alt+t", "40");
  ASSERT_TRUE(run.has("done-dialog")) << run.log;
  EXPECT_EQ(run.number("layers"), 2);
  EXPECT_EQ(run.fact("top-name"), "Glass");
  EXPECT_NE(run.fact("stored-settings").find("glass_refraction=40"), std::string::npos)
      << run.fact("stored-settings");
}

}  // namespace
}  // namespace fur::test
