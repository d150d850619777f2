#pragma once
// GIMP 3 as the shared runs' host: items are objects of libgimp 3, pixels
// come through their GEGL buffers.

#include <libgimp/gimp.h>

#include "canvas_pixels.hpp"
#include "gimp_host.hpp"

namespace fur::plugin {

// The drawables a run of plug-in-fur reads its maps from; null for none.
// Not owned: libgimp keeps its item objects for the plug-in's life.
struct MapDrawables {
  GimpDrawable* density = nullptr;
  GimpDrawable* length = nullptr;
  GimpDrawable* direction = nullptr;
  GimpDrawable* color = nullptr;
};

// The layer the photo comes from: the one drawable, or the layer of a layer
// mask. Throws fur::Error for an indexed image, for no or several drawables,
// or a drawable that is no layer, in the words of the procedure running.
GimpLayer* photo_layer(GimpImage* image, GimpDrawable** drawables, const ToolWording& wording);

// Throws fur::Error (in the words of GIMP 2.10's plug-in) for a map argument
// that is not an item of `image`.
void check_maps(GimpImage* image, const MapDrawables& maps);

// A drawable's pixels and where it sits, for the shared pixel code.
DrawablePixels pixels_of(GimpDrawable* drawable);

// The layer 'Background', the channel 'Density', ...
std::string quoted_name(GimpItem* item);

class Gimp3Host final : public GimpHost {
 public:
  // `layer` from photo_layer; `maps` checked with check_maps.
  Gimp3Host(GimpImage* image, GimpLayer* layer, MapDrawables maps = {});

  CanvasSize canvas() const override { return canvas_; }
  fur::Image read_photo(fur::Image canvas_rgb) const override;
  fur::Image read_photo_alpha() const override;
  fur::Image read_object_mask(const ToolWording& wording) const override;
  MapImages read_maps() const override;
  void add_layer(const NewLayer& layer) override;

  // The layer add_layer added; null before.
  GimpLayer* added_layer() const { return added_; }
  void set_maps(const MapDrawables& maps) { maps_ = maps; }

 private:
  GimpImage* image_;
  GimpLayer* layer_;
  MapDrawables maps_;
  CanvasSize canvas_;
  GimpLayer* added_ = nullptr;
};

}  // namespace fur::plugin
