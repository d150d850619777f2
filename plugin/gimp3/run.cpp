#include "run.hpp"

#include <string>

#include "add_to_image.hpp"
#include "dialogs.hpp"
#include "gimp3_host.hpp"
#include "messages.hpp"

namespace fur::plugin {
namespace {

std::string string_argument(GimpProcedureConfig* config, const char* name) {
  gchar* value = nullptr;
  g_object_get(config, name, &value, nullptr);
  std::string text = value ? value : "";
  g_free(value);
  return text;
}

// libgimp keeps the item objects it hands out until the run ends, so the
// reference g_object_get adds can go at once.
GimpDrawable* drawable_argument(GimpProcedureConfig* config, const char* name) {
  GObject* value = nullptr;
  g_object_get(config, name, &value, nullptr);
  if (!value) return nullptr;
  g_object_unref(value);
  return GIMP_DRAWABLE(value);
}

ObjectRequest object_request(GimpProcedureConfig* config) {
  return {string_argument(config, "preset"), string_argument(config, "settings")};
}

FurRequest fur_request(GimpProcedureConfig* config) {
  FurRequest request;
  static_cast<ObjectRequest&>(request) = object_request(config);
  gboolean depth = FALSE;
  g_object_get(config, "add-depth-channel", &depth, nullptr);
  request.add_depth_channel = depth;
  return request;
}

// A map of the last run that belongs to another image is no map here: as in
// GIMP 2.10, the maps are the image's, and "Repeat" on another image runs without them.
GimpDrawable* map_of(GimpImage* image, GimpDrawable* map, GimpRunMode mode) {
  if (!map || mode == GIMP_RUN_NONINTERACTIVE) return map;
  return gimp_item_get_image(GIMP_ITEM(map)) == image ? map : nullptr;
}

MapDrawables map_arguments(GimpProcedureConfig* config, GimpImage* image, GimpRunMode mode) {
  return {map_of(image, drawable_argument(config, "density-channel"), mode),
          map_of(image, drawable_argument(config, "length-channel"), mode),
          map_of(image, drawable_argument(config, "direction-layer"), mode),
          map_of(image, drawable_argument(config, "color-layer"), mode)};
}

// An interactive run's values are saved in the profile (and on the image)
// by libgimp's config serializer, which cannot write an item: it warns on
// stderr for each map and leaves it out. The maps are the image's and are
// chosen again in the dialog, so the run leaves them out of the saved values itself.
void leave_maps_out_of_saved_values(GimpProcedureConfig* config, GimpRunMode mode) {
  if (mode != GIMP_RUN_INTERACTIVE) return;
  g_object_set(config, "density-channel", nullptr, "length-channel", nullptr, "direction-layer", nullptr,
               "color-layer", nullptr, nullptr);
}

bool has_display() {
  const gchar* name = gimp_display_name();
  return name && *name;
}

GimpValueArray* failure(GimpProcedure* procedure, const std::string& message) {
  return gimp_procedure_new_return_values(procedure, GIMP_PDB_EXECUTION_ERROR,
                                          g_error_new_literal(GIMP_PLUG_IN_ERROR, 0, message.c_str()));
}

GimpValueArray* success(GimpProcedure* procedure, GimpLayer* layer, GimpRunMode mode) {
  if (mode != GIMP_RUN_NONINTERACTIVE) gimp_displays_flush();
  GimpValueArray* values = gimp_procedure_new_return_values(procedure, GIMP_PDB_SUCCESS, nullptr);
  GIMP_VALUES_SET_LAYER(values, 1, layer);
  return values;
}

// Without a display (gimp-console) an interactive run cannot show its
// dialog and takes the last values, as "Repeat" does.
bool wants_dialog(GimpRunMode mode) { return mode == GIMP_RUN_INTERACTIVE && has_display(); }

}  // namespace

GimpValueArray* run_fur(GimpProcedure* procedure, GimpRunMode mode, GimpImage* image, GimpDrawable** drawables,
                        GimpProcedureConfig* config, gpointer) {
  gegl_init(nullptr, nullptr);
  try {
    GimpLayer* layer = photo_layer(image, drawables, kFurWording);
    if (wants_dialog(mode) && !fur_dialog(procedure, config, image, layer))
      return gimp_procedure_new_return_values(procedure, GIMP_PDB_CANCEL, nullptr);
    const MapDrawables maps = map_arguments(config, image, mode);
    check_maps(image, maps);
    Gimp3Host host(image, layer, maps);
    add_fur_to_image(host, fur_request(config));
    leave_maps_out_of_saved_values(config, mode);
    return success(procedure, host.added_layer(), mode);
  } catch (...) {
    return failure(procedure, failure_message(std::current_exception(), kFurWording));
  }
}

GimpValueArray* run_glass(GimpProcedure* procedure, GimpRunMode mode, GimpImage* image, GimpDrawable** drawables,
                          GimpProcedureConfig* config, gpointer) {
  gegl_init(nullptr, nullptr);
  try {
    GimpLayer* layer = photo_layer(image, drawables, kGlassWording);
    if (wants_dialog(mode) && !glass_dialog(procedure, config, image, layer))
      return gimp_procedure_new_return_values(procedure, GIMP_PDB_CANCEL, nullptr);
    Gimp3Host host(image, layer);
    add_glass_to_image(host, object_request(config));
    return success(procedure, host.added_layer(), mode);
  } catch (...) {
    return failure(procedure, failure_message(std::current_exception(), kGlassWording));
  }
}

}  // namespace fur::plugin
