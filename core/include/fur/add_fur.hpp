#pragma once
// The whole job in one call, the same for every host (the `fur` command, the
// GIMP plug-in): the shape from the photo, the strands on it, the lights from
// the photo (or a probe), and the rendered fur layer.

#include "fur/depth.hpp"
#include "fur/grow.hpp"
#include "fur/image.hpp"
#include "fur/lights.hpp"
#include "fur/progress.hpp"
#include "fur/render.hpp"
#include "fur/settings.hpp"
#include "fur/strands.hpp"

namespace fur {

// What a host hands over; every image is the photo's size (the probe any size).
struct FurJob {
  const Image& photo;                 // 3 channels, linear light
  const Image& mask;                  // 1 channel in [0, 1]: the object
  const FurMaps& maps;                // painted density, length and direction maps (each may be empty)
  const Settings& settings;           // resolved and validated
  const Image* color_map = nullptr;   // 3 channels, linear: the fur's colour at each root
  const Image* light_probe = nullptr; // equirectangular, linear: lights instead of the photo
};

// Everything the job computed; hosts keep what they need.
struct FurResult {
  DepthField field;
  Strands strands;
  LightSet lights;
  Image photo_colors;  // the colours the fur took from the photo (fur_colors); empty otherwise
  Image bright_spots;  // the photo's highlights and mirror reflections on the object (fur_colors)
  FurLayer layer;  // the fur alone: rgba with straight alpha, depth, coverage
  float intensity = 1.0f;  // the light intensity it was rendered at (found when `intensity` is auto)
};

// Runs recover_depth, grow_fur, build_lights and render_fur in turn, the fur
// coloured by the colour map or the photo (color_from_photo: fur_colors),
// and with `intensity` auto brightened or darkened to match the object in the
// photo. Throws fur::Error for bad input (empty mask, maps of the wrong size,
// too many strands for memory) and fur::Cancelled when `progress` is cancelled.
FurResult add_fur(const FurJob& job, const Progress& progress = {});

// The fur's colours as add_fur picks them: the colour map when there is one
// (it wins), else, when color_from_photo, the object's reflectance
// (object_reflectance: without its shading, highlights and the colour of
// `lights`) with the share photo_detail of the photo's own colour (clamped to
// [0, 1]) blended back, else none (the model's own colour, fur_diffuse_r/g/b
// or melanin). The photo's highlights and mirror reflections are found in
// every case, for the surface under the fur.
struct FurColors {
  const Image* color_map = nullptr;  // the host's colour map, when given
  Image from_photo;                  // the colours taken from the photo, when they are used
  Image bright_spots;                // 1 channel: the object's highlights and mirror reflections
  const Image* map() const { return color_map ? color_map : from_photo.empty() ? nullptr : &from_photo; }
};
FurColors fur_colors(const Image& photo, const Image& mask, const LightSet& lights, const Image* color_map,
                     const Settings& settings);

// The furry photo: the fur layer over `background` (3 channels, linear, the
// photo's size), with the surface under sparse fur as the settings say
// (paint_over_underlying) and the photo's bright spots filled from their
// surroundings where the fur covers them.
Image composite_result(const FurJob& job, const FurResult& result, const Image& background);

}  // namespace fur
