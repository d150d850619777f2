#include "gimp2_host.hpp"

#include <string>

#include "fur/error.hpp"
#include "item_names.hpp"
#include "layer_output.hpp"
#include "linear_light.hpp"
#include "messages.hpp"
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
  if (!in_image(id, image)) throw Error(not_an_item_message(argument, id));
  return id;
}

CanvasRect selection_bounds(gint32 image) {
  gboolean selected = FALSE;
  gint x1 = 0, y1 = 0, x2 = 0, y2 = 0;
  gimp_selection_bounds(image, &selected, &x1, &y1, &x2, &y2);
  return selected ? CanvasRect{x1, y1, x2 - x1, y2 - y1} : CanvasRect{};
}

}  // namespace

gint32 photo_layer(const ObjectArguments& a, const ToolWording& wording) {
  if (!gimp_image_is_valid(a.image)) throw Error("the image " + std::to_string(a.image) + " does not exist");
  if (gimp_image_base_type(a.image) == GIMP_INDEXED) throw Error(indexed_image_message(wording));
  if (!in_image(a.drawable, a.image))
    throw Error("the drawable " + std::to_string(a.drawable) + " is not in this image");
  if (gimp_item_is_layer_mask(a.drawable)) return gimp_layer_from_mask(a.drawable);
  if (!gimp_item_is_layer(a.drawable)) throw Error(not_a_layer_message(quoted_name(a.drawable), wording));
  return a.drawable;
}

MapItems map_items(const FurArguments& a) {
  return {map_item(a.density_channel, a.image, "density-channel"),
          map_item(a.length_channel, a.image, "length-channel"),
          map_item(a.direction_layer, a.image, "direction-layer"),
          map_item(a.color_layer, a.image, "color-layer")};
}

DrawablePixels pixels_of(gint32 drawable) {
  gint x = 0, y = 0;
  gimp_drawable_offsets(drawable, &x, &y);
  return DrawablePixels(gimp_drawable_get_buffer(drawable), gimp_drawable_get_format(drawable),
                        {x, y, gimp_drawable_width(drawable), gimp_drawable_height(drawable)});
}

Gimp2Host::Gimp2Host(gint32 image, gint32 layer, MapItems maps)
    : image_(image), layer_(layer), maps_(maps),
      canvas_{gimp_image_width(image), gimp_image_height(image)} {}

fur::Image Gimp2Host::read_photo(fur::Image canvas_rgb) const {
  return read_linear_rgb(pixels_of(layer_), std::move(canvas_rgb));
}

fur::Image Gimp2Host::read_photo_alpha() const {
  return gimp_drawable_has_alpha(layer_) ? read_map(pixels_of(layer_), Components::alpha, canvas_) : fur::Image{};
}

fur::Image Gimp2Host::read_object_mask(const ToolWording& wording) const {
  const DrawablePixels layer = pixels_of(layer_);
  ObjectSources sources{.layer = layer, .layer_has_alpha = gimp_drawable_has_alpha(layer_) != 0,
                        .layer_name = quoted_name(layer_)};
  if (!gimp_selection_is_empty(image_))
    sources.selection.emplace(pixels_of(gimp_image_get_selection(image_)), selection_bounds(image_));
  return object_mask(sources, canvas_, wording);
}

MapImages Gimp2Host::read_maps() const {
  MapImages images;
  if (maps_.density) images.maps.density = read_map(pixels_of(*maps_.density), Components::colour, canvas_);
  if (maps_.length) images.maps.length = read_map(pixels_of(*maps_.length), Components::colour, canvas_);
  if (maps_.direction)
    images.maps.direction = as_rgb(read_map(pixels_of(*maps_.direction), Components::colour, canvas_));
  if (maps_.color)
    images.color = read_linear_rgb(pixels_of(*maps_.color), fur::Image(canvas_.width, canvas_.height, 3));
  return images;
}

void Gimp2Host::add_layer(const NewLayer& layer) {
  const gint32 created = new_rgba_layer(image_, layer.name, layer.rgba);
  gint32 channel = -1;
  try {
    if (layer.depth) channel = new_depth_channel(image_, *layer.depth);
  } catch (...) {
    gimp_item_delete(created);  // never inserted: nothing in the image changed
    throw;
  }
  insert_above(image_, layer_, created, channel);
  added_ = created;
}

}  // namespace fur::plugin
