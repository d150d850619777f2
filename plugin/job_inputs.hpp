#pragma once
// Everything the core needs, read from the image: the photo and the object
// mask (all glass needs), the painted maps and the colour layer, each the
// canvas's size.

#include <libgimp/gimp.h>

#include "arguments.hpp"
#include "canvas_pixels.hpp"
#include "fur/grow.hpp"
#include "fur/image.hpp"
#include "tool_wording.hpp"

namespace fur::plugin {

struct ObjectInputs {
  fur::Image photo;  // 3 channels, linear light
  fur::Image mask;   // 1 channel in [0, 1]
};

struct JobInputs {
  fur::Image photo;  // 3 channels, linear light
  fur::Image mask;   // 1 channel in [0, 1]
  fur::FurMaps maps;
  fur::Image color;  // 3 channels, linear light; empty when there is no colour layer
};

// The layer the photo comes from: the drawable, or the layer of a layer mask.
// Throws fur::Error for an indexed image, or a drawable that is no layer of
// it, in the words of the procedure running.
gint32 photo_layer(const ObjectArguments& arguments, const ToolWording& wording);

// Reads the photo of `layer` (from photo_layer) and the object mask. Throws
// fur::Error for an image too large and for a missing object.
ObjectInputs read_object_inputs(const ObjectArguments& arguments, gint32 layer, const ToolWording& wording);

// plug-in-fur's painted maps and colour layer alone, the canvas's size.
// Throws fur::Error for a map argument that is not an item of the image.
struct MapInputs {
  fur::FurMaps maps;
  fur::Image color;  // 3 channels, linear light; empty when there is no colour layer
};
MapInputs read_map_inputs(const FurArguments& arguments, CanvasSize canvas);

// The same and plug-in-fur's maps. Throws fur::Error also for a map argument
// that is not an item of the image.
JobInputs read_job_inputs(const FurArguments& arguments, gint32 layer);

}  // namespace fur::plugin
