#include "gimp3_host.hpp"

#include <string>

#include "fur/error.hpp"
#include "linear_light.hpp"
#include "messages.hpp"
#include "object_mask.hpp"
#include "stored_values.hpp"

namespace fur::plugin {
namespace {

GimpDrawable* as_drawable(GimpLayer* layer) { return GIMP_DRAWABLE(layer); }

void check_map(GimpImage* image, GimpDrawable* map, const char* argument) {
  if (map && gimp_item_get_image(GIMP_ITEM(map)) != image)
    throw Error(not_an_item_message(argument, gimp_item_get_id(GIMP_ITEM(map))));
}

CanvasRect selection_bounds(GimpImage* image) {
  gboolean selected = FALSE;
  gint x1 = 0, y1 = 0, x2 = 0, y2 = 0;
  gimp_selection_bounds(image, &selected, &x1, &y1, &x2, &y2);
  return selected ? CanvasRect{x1, y1, x2 - x1, y2 - y1} : CanvasRect{};
}

[[noreturn]] void gimp_failed(const char* what) {
  const char* reason = gimp_pdb_get_last_error(gimp_get_pdb());
  throw Error(std::string("GIMP could not ") + what + (reason && *reason ? std::string(": ") + reason : ""));
}

// Fills `drawable`, just made, with `fill`; deletes it when that fails.
template <typename Fill>
void fill_new(GimpDrawable* drawable, Fill fill) {
  try {
    fill(pixels_of(drawable));
  } catch (...) {
    gimp_item_delete(GIMP_ITEM(drawable));  // never inserted: nothing in the image changed
    throw;
  }
}

}  // namespace

GimpLayer* photo_layer(GimpImage* image, GimpDrawable** drawables, const ToolWording& wording) {
  if (gimp_image_get_base_type(image) == GIMP_INDEXED) throw Error(indexed_image_message(wording));
  const gsize count = drawables ? gimp_core_object_array_get_length(reinterpret_cast<GObject**>(drawables)) : 0;
  if (count != 1)
    throw Error(std::string(wording.title) + " works on one layer, the photo's, and " +
                (count == 0 ? std::string("no layer is") : std::to_string(count) + " drawables are") +
                " selected: click the photo's layer alone in the Layers dialog, then run " + wording.title +
                " again.");
  GimpDrawable* drawable = drawables[0];
  if (GIMP_IS_LAYER_MASK(drawable)) return gimp_layer_from_mask(GIMP_LAYER_MASK(drawable));
  if (!GIMP_IS_LAYER(drawable)) throw Error(not_a_layer_message(quoted_name(GIMP_ITEM(drawable)), wording));
  return GIMP_LAYER(drawable);
}

void check_maps(GimpImage* image, const MapDrawables& maps) {
  check_map(image, maps.density, "density-channel");
  check_map(image, maps.length, "length-channel");
  check_map(image, maps.direction, "direction-layer");
  check_map(image, maps.color, "color-layer");
}

DrawablePixels pixels_of(GimpDrawable* drawable) {
  gint x = 0, y = 0;
  gimp_drawable_get_offsets(drawable, &x, &y);
  return DrawablePixels(gimp_drawable_get_buffer(drawable), gimp_drawable_get_format(drawable),
                        {x, y, gimp_drawable_get_width(drawable), gimp_drawable_get_height(drawable)});
}

std::string quoted_name(GimpItem* item) {
  const char* kind = GIMP_IS_LAYER_MASK(item) ? "the layer mask" : GIMP_IS_CHANNEL(item) ? "the channel" : "the layer";
  gchar* name = gimp_item_get_name(item);
  std::string text = std::string(kind) + " '" + (name ? name : "") + "'";
  g_free(name);
  return text;
}

Gimp3Host::Gimp3Host(GimpImage* image, GimpLayer* layer, MapDrawables maps)
    : image_(image), layer_(layer), maps_(maps),
      canvas_{gimp_image_get_width(image), gimp_image_get_height(image)} {}

fur::Image Gimp3Host::read_photo(fur::Image canvas_rgb) const {
  return read_linear_rgb(pixels_of(as_drawable(layer_)), std::move(canvas_rgb));
}

fur::Image Gimp3Host::read_photo_alpha() const {
  GimpDrawable* layer = as_drawable(layer_);
  return gimp_drawable_has_alpha(layer) ? read_map(pixels_of(layer), Components::alpha, canvas_) : fur::Image{};
}

fur::Image Gimp3Host::read_object_mask(const ToolWording& wording) const {
  GimpDrawable* drawable = as_drawable(layer_);
  const DrawablePixels layer = pixels_of(drawable);
  ObjectSources sources{.layer = layer, .layer_has_alpha = gimp_drawable_has_alpha(drawable) != 0,
                        .layer_name = quoted_name(GIMP_ITEM(layer_))};
  if (!gimp_selection_is_empty(image_))
    sources.selection.emplace(pixels_of(GIMP_DRAWABLE(gimp_image_get_selection(image_))), selection_bounds(image_));
  return object_mask(sources, canvas_, wording);
}

MapImages Gimp3Host::read_maps() const {
  MapImages images;
  if (maps_.density) images.maps.density = read_map(pixels_of(maps_.density), Components::colour, canvas_);
  if (maps_.length) images.maps.length = read_map(pixels_of(maps_.length), Components::colour, canvas_);
  if (maps_.direction)
    images.maps.direction = as_rgb(read_map(pixels_of(maps_.direction), Components::colour, canvas_));
  if (maps_.color)
    images.color = read_linear_rgb(pixels_of(maps_.color), fur::Image(canvas_.width, canvas_.height, 3));
  return images;
}

void Gimp3Host::add_layer(const NewLayer& layer) {
  const GimpImageType type = gimp_image_get_base_type(image_) == GIMP_GRAY ? GIMP_GRAYA_IMAGE : GIMP_RGBA_IMAGE;
  GimpLayer* created = gimp_layer_new(image_, layer.name, layer.rgba.width, layer.rgba.height, type, 100.0,
                                      GIMP_LAYER_MODE_NORMAL);
  if (!created) gimp_failed((std::string("create the layer \"") + layer.name + "\"").c_str());
  // GIMP's layers hold straight alpha, as the core's layers do.
  fill_new(GIMP_DRAWABLE(created), [&](const DrawablePixels& pixels) { write_linear_rgba(pixels, layer.rgba); });

  GimpChannel* channel = nullptr;
  if (layer.depth) {
    GeglColor* black = gegl_color_new("black");
    channel = gimp_channel_new(image_, "Fur depth", layer.depth->width, layer.depth->height, 50.0, black);
    g_object_unref(black);
    if (!channel) {
      gimp_item_delete(GIMP_ITEM(created));
      gimp_failed("create the depth channel");
    }
    // Hidden, so that the image looks as before.
    gimp_item_set_visible(GIMP_ITEM(channel), FALSE);
    try {
      fill_new(GIMP_DRAWABLE(channel), [&](const DrawablePixels& pixels) { write_stored_values(pixels, *layer.depth); });
    } catch (...) {
      gimp_item_delete(GIMP_ITEM(created));
      throw;
    }
  }

  GimpItem* parent = gimp_item_get_parent(GIMP_ITEM(layer_));
  const gint position = gimp_image_get_item_position(image_, GIMP_ITEM(layer_));
  gimp_image_undo_group_start(image_);
  const gboolean inserted =
      gimp_image_insert_layer(image_, created, parent ? GIMP_LAYER(parent) : nullptr, position) &&
      (!channel || gimp_image_insert_channel(image_, channel, nullptr, 0));
  gimp_image_undo_group_end(image_);
  if (!inserted) gimp_failed("add the new layer to the image");
  added_ = created;
}

}  // namespace fur::plugin
