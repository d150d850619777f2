// The dialogs in GIMP with its interface (under Xvfb), as a user meets
// them: Filters > Render > Fur... (and Glass...) opens the dialog, whose live
// preview shows the fur (the glass) over the photo; switching the preview off
// shows the photo without it, which is how the test finds the preview on the
// screenshot (preview_on_screen.hpp). The tests then pick a preset (fur), type a new
// value for a setting, press OK and find the new layer, rendered with that
// value, and the preset and the value among the stored last values (GIMP
// 2.10: the procedure's data; GIMP 3: its config's last values, which the
// next run's dialog opens on). The screenshots are kept as plugin_dialog.png
// and glass_dialog.png (with the preview off: plugin_dialog_off.png,
// glass_dialog_off.png) in the test's working folder, to be looked at.

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include "fur_scenario.hpp"
#include "preview_on_screen.hpp"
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
std::string dialog_batch2(const std::filesystem::path& photo, const char* procedure,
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

// GIMP 3 keeps a procedure's last values in its config's file, which an
// interactive run's dialog opens on; the test writes the one the run starts from.
void store_last_values3(const char* procedure, const std::string& settings) {
  const auto file = gimp_profile().last_values3(procedure);
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file) << "# settings\n\n(preset \"\")\n(settings \"" << settings << "\")\n\n# end of settings\n";
}

// The same in GIMP 3, whose Script-Fu passes the drawables as a vector; then
// runs `procedure` interactively again, whose dialog opens on the last
// values (the top layer exported as again.tif).
std::string dialog_batch3(const std::filesystem::path& photo, const char* procedure, const ScratchDir& dir) {
  const std::string extra = std::string(procedure) == "plug-in-fur" ? " -1 -1 -1 -1 FALSE" : "";
  const std::string call = "(" + std::string(procedure) + " RUN-INTERACTIVE image (vector source) \"\" \"\"" + extra + ")\n";
  return "(let* ((image (fur-test-load " + scheme_string(photo.string()) + "))\n"
         "       (source (fur-test-source image)))\n"
         "  (gimp-message-set-handler CONSOLE)\n"
         "  (gimp-image-select-ellipse image CHANNEL-OP-REPLACE " +
         std::to_string(kSelection.x) + " " + std::to_string(kSelection.y) + " " +
         std::to_string(kSelection.width) + " " + std::to_string(kSelection.height) + ")\n"
         "  (gimp-display-new image)\n"
         "  (fur-test-report \"ready\" 1)\n  " + call +
         "  (let ((top (fur-test-top-layer image)))\n"
         "    (fur-test-report \"layers\" (fur-test-layer-count image))\n"
         "    (fur-test-report \"top-name\" (car (gimp-item-get-name top)))\n"
         "    (fur-test-export image top " + scheme_string(dir.file("top.tif").string()) + "))\n"
         "  (fur-test-report \"again\" 1)\n  " + call +
         "  (fur-test-report \"layers-again\" (fur-test-layer-count image))\n"
         "  (fur-test-export image (fur-test-top-layer image) " + scheme_string(dir.file("again.tif").string()) + ")\n"
         "  (fur-test-done \"dialog\"))";
}

std::string dialog_batch(const std::filesystem::path& photo, const char* procedure, const std::string& settings,
                         const ScratchDir& dir) {
  if (gimp_version().major < 3) return dialog_batch2(photo, procedure, settings, dir);
  store_last_values3(procedure, settings);
  return dialog_batch3(photo, procedure, dir);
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

  // Screenshots until two in a row, a second apart, are the same and
  // `ready` holds for it, at most `limit`; the last one.
  ExportedLayer settled(const std::string& window, const std::string& name, std::chrono::seconds limit,
                        const std::function<bool(const ExportedLayer&)>& ready = {}) {
    ExportedLayer last = screenshot(window, name);
    const auto deadline = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(1s);
      ExportedLayer now = screenshot(window, name);
      if (!now.values.empty() && now.values == last.values && (!ready || ready(now))) return now;
      last = std::move(now);
    }
    return last;
  }

 private:
  Environment env_;
  const ScratchDir& dir_;
};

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
  OpenDialog(const char* procedure, const char* title, const std::string& settings) : title_(title) {
    const Scene scene = render_diffuse(Shape::sphere, kSize, {-1, -0.5f, 0.6f}, 0.1f);
    const auto photo = dir_.file("dialog-photo.png");
    write_sample(photo, scene.rgb, SampleFormat::png8);
    photo_ = read_exported_layer(photo);
    Environment environment = gimp_profile().environment();
    environment["DISPLAY"] = display_.name();
    std::vector<std::string> args{"--no-splash"};
    for (std::string& a : batch_arguments({dialog_batch(photo, procedure, settings, dir_)}))
      args.push_back(std::move(a));
    gimp_ = std::make_unique<Process>(gimp_version().gui, args, environment, log());
    desk_ = std::make_unique<Desk>(display_.name(), dir_);
    if (wait_for_text(log(), "fur-test: ready=1", *gimp_)) window_ = desk_->find_window(title);
  }

  std::filesystem::path log() const { return dir_.file("gimp.log"); }

  // A screenshot kept in the test's working folder, to be looked at.
  void keep(const std::string& screenshot, const std::string& as) const {
    if (std::filesystem::exists(dir_.file(screenshot)))
      std::filesystem::copy_file(dir_.file(screenshot), std::filesystem::absolute(as),
                                 std::filesystem::copy_options::overwrite_existing);
  }
  const std::string& window() const { return window_; }
  Desk& desk() { return *desk_; }
  const ScratchDir& dir() const { return dir_; }

  // Switches the preview off, finds the photo it then shows on the screen,
  // switches it on again and reads what it shows there once it holds still
  // and is no longer black (at most two minutes). Kept as `name`.png and,
  // switched off, `name`_off.png. Nothing when the preview switched off
  // shows no photo.
  std::optional<PreviewReading> preview_reading(const std::string& name, double reach) {
    // A key pressed while the new window still takes its place may be lost:
    // the dialog first holds still, and a second press follows if the first
    // showed no photo (found, the preview is off whichever press switched it).
    desk_->settled(window_, "opened.png", 60s);
    std::optional<ScreenPoint> corner;
    for (int press = 0; press < 2 && !corner; ++press) {
      desk_->press(window_, "alt+p");  // "Preview"
      corner = find_photo(desk_->settled(window_, "preview-off.png", 30s), photo_);
    }
    keep("preview-off.png", name + "_off.png");
    if (!corner) return std::nullopt;
    desk_->press(window_, "alt+p");
    const auto reading = [&](const ExportedLayer& screen) {
      return read_preview(screen, *corner, photo_, kSelection, reach);
    };
    const ExportedLayer on = desk_->settled(window_, "preview-on.png", 120s,
                                            [&](const ExportedLayer& screen) { return reading(screen).black < 0.01; });
    keep("preview-on.png", name + ".png");
    return reading(on);
  }

  // Picks the preset menu's next entry (Alt+S, Down: the first shipped
  // preset after "Defaults").
  bool next_preset() {
    const bool picked = desk_->press(window_, "alt+s Down");
    std::this_thread::sleep_for(1s);
    return picked;
  }

  // Types `value` into the slider that `mnemonic` reaches, then presses OK
  // and waits for the batch to go on to its end. In GIMP 3 the batch runs
  // the procedure again: its dialog, on the last values, is accepted as it opens.
  GimpRun set_and_accept(const std::string& mnemonic, const std::string& value) {
    const bool typed = desk_->press(window_, mnemonic + " ctrl+a") && desk_->type(window_, value) &&
                       desk_->press(window_, "Tab");
    std::this_thread::sleep_for(1s);
    bool accepted = typed && desk_->press(window_, "alt+o");
    if (accepted && gimp_version().major >= 3) {
      accepted = wait_for_text(log(), "fur-test: again=1", *gimp_);
      const std::string again = accepted ? desk_->find_window(title_) : "";
      if (!again.empty()) desk_->settled(again, "again.png", 60s);
      accepted = !again.empty() && desk_->press(again, "alt+o");
    }
    const bool done = accepted && wait_for_text(log(), "fur-test: done-dialog=1", *gimp_);
    const int exit_code = done ? gimp_->wait(kLimit) : -1;
    return gimp_run_of(exit_code, file_text(log()));
  }

 private:
  std::string title_;
  ScratchDir dir_;
  ExportedLayer photo_;  // as GIMP opened it
  VirtualDisplay display_;
  std::unique_ptr<Process> gimp_;
  std::unique_ptr<Desk> desk_;
  std::string window_;
};

TEST(PluginDialog, PreviewShowsFurAndOkRendersThePresetWithTheChangedSetting) {
  OpenDialog dialog("plug-in-fur", "Fur", kDialogSettings);
  ASSERT_FALSE(dialog.window().empty()) << "no dialog \"Fur\" appeared\n" << file_text(dialog.log());
  // The fur covers the selection, a third of the 256x256 preview: many
  // pixels well inside it change (about 0.6 of them, quick or full pass),
  // not to one flat colour, while beyond the strands' reach the photo shows
  // as it is. A black preview or the bare photo fails.
  const std::optional<PreviewReading> preview = dialog.preview_reading("plugin_dialog", strand_reach(kSize));
  ASSERT_TRUE(preview) << "the preview switched off does not show the photo";
  std::cout << "fur preview: " << *preview << "\n";
  EXPECT_LT(preview->black, 0.01) << *preview;
  EXPECT_GT(preview->changed_inside, 0.3) << "the preview shows no fur: " << *preview;
  EXPECT_GT(preview->luminance_spread_inside, 0.02) << "the preview shows one flat colour: " << *preview;
  EXPECT_GT(preview->photo_outside, 0.95) << "the preview shows no photo around the fur: " << *preview;

  // The first shipped preset (black-mink, in name order), then Alt+L
  // reaches "Length" on the first page.
  ASSERT_TRUE(dialog.next_preset());
  const GimpRun run = dialog.set_and_accept("alt+l", "0.08");
  ASSERT_TRUE(run.has("done-dialog")) << run.log;
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.number("layers"), 2);
  EXPECT_EQ(run.fact("top-name"), "Fur");
  // GIMP 2.10: kept as the preset and what differs from it (the preset
  // replaced the settings the dialog opened with); GIMP 3 keeps its config,
  // which the second run below opens on.
  if (gimp_version().major < 3) {
    EXPECT_EQ(run.fact("stored-preset"), "black-mink");
    EXPECT_EQ(run.fact("stored-settings"), "hair_length=0.08");
  }
  // Strands of 0.08 x 256 = 20 pixels hang well past where the default
  // 0.03 (8 pixels) reaches.
  const ExportedLayer fur = read_exported_layer(dialog.dir().file("top.tif"));
  EXPECT_GT(fur_reach(fur), 12);
  if (gimp_version().major >= 3) {
    // The next run's dialog opened on the preset and the length: OK rendered the same fur again.
    EXPECT_EQ(run.number("layers-again"), 3);
    const ExportedLayer again = read_exported_layer(dialog.dir().file("again.tif"));
    EXPECT_EQ(again.values, fur.values) << "the second run did not start from the last values";
  }
}

TEST(PluginDialog, GlassPreviewShowsGlassAndOkRendersTheChangedSetting) {
  OpenDialog dialog("plug-in-fur-glass", "Glass", "");
  ASSERT_FALSE(dialog.window().empty()) << "no dialog \"Glass\" appeared\n" << file_text(dialog.log());
  // The glass bends the photo inside the selection and leaves it as it is
  // a few pixels beyond (the rounded edge).
  const std::optional<PreviewReading> preview = dialog.preview_reading("glass_dialog", 8.0);
  ASSERT_TRUE(preview) << "the preview switched off does not show the photo";
  std::cout << "glass preview: " << *preview << "\n";
  EXPECT_LT(preview->black, 0.01) << *preview;
  EXPECT_GT(preview->changed_inside, 0.2) << "the preview shows no glass: " << *preview;
  EXPECT_GT(preview->photo_outside, 0.95) << "the preview shows no photo around the glass: " << *preview;

  // Alt+T reaches "Refraction" on the first page.
  const GimpRun run = dialog.set_and_accept("alt+t", "40");
  ASSERT_TRUE(run.has("done-dialog")) << run.log;
  EXPECT_EQ(run.number("layers"), 2);
  EXPECT_EQ(run.fact("top-name"), "Glass");
  if (gimp_version().major < 3) {
    EXPECT_NE(run.fact("stored-settings").find("glass_refraction=40"), std::string::npos)
        << run.fact("stored-settings");
  } else {
    // The next run's dialog opened on the refraction: OK rendered the same glass again.
    EXPECT_EQ(read_exported_layer(dialog.dir().file("again.tif")).values,
              read_exported_layer(dialog.dir().file("top.tif")).values);
  }
}

}  // namespace
}  // namespace fur::test
