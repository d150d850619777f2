#include "add_to_image.hpp"

#include <algorithm>
#include <future>

#include "fur/add_fur.hpp"
#include "fur/error.hpp"
#include "fur/glass.hpp"
#include "fur/resolve_settings.hpp"
#include "phase_timing.hpp"
#include "preset_folders.hpp"
#include "progress_bar.hpp"

namespace fur::plugin {
namespace {

void check_size(CanvasSize canvas, const ToolWording& wording) {
  if (std::size_t(canvas.width) * canvas.height > fur::max_image_pixels)
    throw Error("The image is " + std::to_string(canvas.width) + "x" + std::to_string(canvas.height) +
                " pixels, more than Fur works on (" + std::to_string(fur::max_image_pixels / 1000000) +
                " megapixels): scale it down or crop it, then run " + wording.title + " again.");
}

// The fur's height scaled to 1 at its highest, as the channel shows it.
fur::Image normalized_depth(const fur::Image& depth) {
  fur::Image out = depth;
  const float highest = out.pixels.empty() ? 0.0f : *std::max_element(out.pixels.begin(), out.pixels.end());
  if (highest > 0.0f)
    for (float& v : out.pixels) v = std::max(0.0f, v / highest);
  return out;
}

}  // namespace

fur::Settings request_settings(const Host& host, const ObjectRequest& request) {
  const std::vector<std::filesystem::path> folders = preset_folders(host.gimp_directory());
  return fur::resolve_settings(
      {.preset = request.preset, .preset_folders = folders, .settings_string = request.settings});
}

ObjectInputs read_object_inputs(const Host& host, const ToolWording& wording) {
  const CanvasSize canvas = host.canvas();
  check_size(canvas, wording);
  // Fresh memory is slow to come by: a 12-megapixel photo's floats take a
  // fifth of a second on the 2-core reference machine, so they are
  // allocated on another thread while the mask comes from GIMP.
  auto photo_pixels = std::async(std::launch::async, [canvas] { return fur::Image(canvas.width, canvas.height, 3); });
  ObjectInputs inputs;
  inputs.mask = host.read_object_mask(wording);
  inputs.photo = host.read_photo(photo_pixels.get());
  return inputs;
}

fur::PreviewInputs object_preview_inputs(const Host& host, const ToolWording& wording) {
  ObjectInputs in = read_object_inputs(host, wording);
  fur::PreviewInputs full;
  full.alpha = host.read_photo_alpha();
  full.photo = std::move(in.photo);
  full.mask = std::move(in.mask);
  return full;
}

void add_fur_to_image(Host& host, const FurRequest& request) {
  PhaseTiming timing;
  const fur::Settings settings = request_settings(host, request);
  ObjectInputs object = read_object_inputs(host, kFurWording);
  const MapImages maps = host.read_maps();
  timing.phase_done("read");

  // The progress bar, and with it GIMP's cancel (which kills the plug-in),
  // ends with the core: only after that does the image change.
  fur::FurResult result;
  {
    ProgressBar bar(host, kFurWording.title);
    const fur::FurJob job{.photo = object.photo, .mask = object.mask, .maps = maps.maps, .settings = settings,
                          .color_map = maps.color.empty() ? nullptr : &maps.color};
    result = fur::add_fur(job, bar.progress());
  }
  timing.phase_done("core");

  const fur::Image depth = request.add_depth_channel ? normalized_depth(result.layer.depth) : fur::Image{};
  host.add_layer({"Fur", result.layer.rgba, request.add_depth_channel ? &depth : nullptr});
  timing.phase_done("write");
}

void add_glass_to_image(Host& host, const ObjectRequest& request) {
  PhaseTiming timing;
  const fur::Settings settings = request_settings(host, request);
  const ObjectInputs inputs = read_object_inputs(host, kGlassWording);
  timing.phase_done("read");

  // As for fur: a cancel in the progress bar kills the plug-in before the
  // image has changed, since the layer goes in only after the core is done.
  fur::Image glass;
  {
    ProgressBar bar(host, kGlassWording.title);
    glass = fur::make_glass(inputs.photo, inputs.mask, settings, bar.progress());
  }
  timing.phase_done("core");

  host.add_layer({"Glass", glass, nullptr});
  timing.phase_done("write");
}

}  // namespace fur::plugin
