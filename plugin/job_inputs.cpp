#include "job_inputs.hpp"

#include <future>
#include <optional>
#include <string>
#include <utility>

#include "canvas_pixels.hpp"
#include "fur/error.hpp"
#include "item_names.hpp"
#include "linear_light.hpp"
#include "object_mask.hpp"
#include "stored_values.hpp"

namespace fur::plugin {
namespace {

bool in_image(gint32 item, gint32 image) {
  return gimp_item_is_valid(item) && gimp_item_get_image(item) == image;
}

// A map argument: none for -1 (or 0, which no item has), else an item of the image.
std::optional<gint32> map_item(gint32 id, gint32 image, const char* argument) {
  if (id <= 0) return std::nullopt;
  if (!in_image(id, image))
    throw Error(std::string(argument) + " " + std::to_string(id) +
                " is not an item of this image: give one of its channels or layers, or -1 for none");
  return id;
}

void check_mode(gint32 image, const ToolWording& wording) {
  if (gimp_image_base_type(image) == GIMP_INDEXED)
    throw Error(std::string(wording.title) + " works on RGB and grayscale images, and this image is "
                "indexed: convert it with Image > Mode > RGB, then run " + wording.title + " again.");
}

}  // namespace

gint32 photo_layer(const ObjectArguments& a, const ToolWording& wording) {
  if (!gimp_image_is_valid(a.image)) throw Error("the image " + std::to_string(a.image) + " does not exist");
  check_mode(a.image, wording);
  if (!in_image(a.drawable, a.image))
    throw Error("the drawable " + std::to_string(a.drawable) + " is not in this image");
  if (gimp_item_is_layer_mask(a.drawable)) return gimp_layer_from_mask(a.drawable);
  if (!gimp_item_is_layer(a.drawable))
    throw Error(std::string(wording.title) + " takes the photo from a layer, but the active drawable is " +
                quoted_name(a.drawable) + ": click the photo's layer in the Layers dialog, then run " +
                wording.title + " again.");
  return a.drawable;
}

ObjectInputs read_object_inputs(const ObjectArguments& a, gint32 layer, const ToolWording& wording) {
  const CanvasSize canvas = canvas_of(a.image);
  if (std::size_t(canvas.width) * canvas.height > fur::max_image_pixels)
    throw Error("The image is " + std::to_string(canvas.width) + "x" + std::to_string(canvas.height) +
                " pixels, more than Fur works on (" + std::to_string(fur::max_image_pixels / 1000000) +
                " megapixels): scale it down or crop it, then run " + wording.title + " again.");
  // Fresh memory is slow to come by: a 12-megapixel photo's floats take a
  // fifth of a second on the 2-core reference machine, so they are
  // allocated on another thread while the mask comes from GIMP.
  auto photo_pixels = std::async(std::launch::async, [canvas] { return fur::Image(canvas.width, canvas.height, 3); });
  ObjectInputs inputs;
  inputs.mask = object_mask(a.image, layer, canvas, wording);
  inputs.photo = read_linear_rgb(layer, photo_pixels.get());
  return inputs;
}

namespace {

// The map arguments that name an item, checked.
struct MapItems {
  std::optional<gint32> density, length, direction, color;
};

MapItems map_items(const FurArguments& a) {
  return {map_item(a.density_channel, a.image, "density-channel"),
          map_item(a.length_channel, a.image, "length-channel"),
          map_item(a.direction_layer, a.image, "direction-layer"),
          map_item(a.color_layer, a.image, "color-layer")};
}

MapInputs read_maps(const MapItems& items, CanvasSize canvas) {
  MapInputs inputs;
  if (items.density) inputs.maps.density = read_map(*items.density, Components::colour, canvas);
  if (items.length) inputs.maps.length = read_map(*items.length, Components::colour, canvas);
  if (items.direction) inputs.maps.direction = as_rgb(read_map(*items.direction, Components::colour, canvas));
  if (items.color) inputs.color = read_linear_rgb(*items.color, fur::Image(canvas.width, canvas.height, 3));
  return inputs;
}

}  // namespace

MapInputs read_map_inputs(const FurArguments& a, CanvasSize canvas) { return read_maps(map_items(a), canvas); }

JobInputs read_job_inputs(const FurArguments& a, gint32 layer) {
  const MapItems items = map_items(a);  // every argument is checked before the first pixel is read
  ObjectInputs object = read_object_inputs(a, layer, kFurWording);
  MapInputs maps = read_maps(items, {object.photo.width, object.photo.height});
  return JobInputs{std::move(object.photo), std::move(object.mask), std::move(maps.maps), std::move(maps.color)};
}

}  // namespace fur::plugin
