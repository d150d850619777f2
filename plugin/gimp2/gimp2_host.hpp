#pragma once
// GIMP 2.10 as the shared runs' host: items are IDs, pixels come through
// libgimp 2.10's GEGL buffers.

#include <libgimp/gimp.h>

#include <optional>

#include "arguments.hpp"
#include "canvas_pixels.hpp"
#include "gimp_host.hpp"

namespace fur::plugin {

// The layer the photo comes from: the drawable, or the layer of a layer mask.
// Throws fur::Error for an indexed image, or a drawable that is no layer of
// it, in the words of the procedure running.
gint32 photo_layer(const ObjectArguments& arguments, const ToolWording& wording);

// plug-in-fur's map arguments that name an item. Throws fur::Error for one
// that is not an item of the image.
struct MapItems {
  std::optional<gint32> density, length, direction, color;
};
MapItems map_items(const FurArguments& arguments);

// A drawable's pixels and where it sits, for the shared pixel code.
DrawablePixels pixels_of(gint32 drawable);

class Gimp2Host final : public GimpHost {
 public:
  // `layer` from photo_layer; `maps` from map_items (none for plug-in-fur-glass).
  Gimp2Host(gint32 image, gint32 layer, MapItems maps = {});

  CanvasSize canvas() const override { return canvas_; }
  fur::Image read_photo(fur::Image canvas_rgb) const override;
  fur::Image read_photo_alpha() const override;
  fur::Image read_object_mask(const ToolWording& wording) const override;
  MapImages read_maps() const override;
  void add_layer(const NewLayer& layer) override;

  // The layer add_layer added; -1 before.
  gint32 added_layer() const { return added_; }
  // The maps read (also when the dialog picks others).
  void set_maps(const MapItems& maps) { maps_ = maps; }

 private:
  gint32 image_;
  gint32 layer_;
  MapItems maps_;
  CanvasSize canvas_;
  gint32 added_ = -1;
};

}  // namespace fur::plugin
