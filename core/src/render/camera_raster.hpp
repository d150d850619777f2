#pragma once
// Primary visibility: what the orthographic camera sees of the strands,
// rasterised into `samples` stratified point samples a pixel (section 4.5's
// renderer, RenderMan, did the same: it rasterises curves rather than tracing
// camera rays, which cost one curve intersection and one filter call per
// strand crossed). Each ribbon piece becomes one fragment of every pixel it
// reaches, with the mask of the samples it covers; a pixel's fragments are
// composited front to back per sample (pixel_fragments.hpp). Tiles no
// segment reaches and pixels no piece comes near cost nothing.

#include <cstdint>

#include "fur/depth.hpp"
#include "fur/progress.hpp"
#include "fur/render.hpp"
#include "render/strand_ribbons.hpp"

namespace fur {

// The most camera samples a pixel (the settings' range).
inline constexpr int kMaxCameraSamples = 256;

// Fills `layer` (its rgba, depth and coverage are the image's size, empty):
// the ribbons over the surface of `field`, which hides whatever lies below
// it, seen by `samples` point samples a pixel. Sample positions come from
// `seed`; throws fur::Cancelled on cancel.
void rasterise_strands(const StrandRibbons& ribbons, const DepthField& field, int samples, std::uint64_t seed,
                       FurLayer& layer, const Progress& progress);

// The most memory one rendering thread holds for `samples` a pixel.
std::uint64_t raster_thread_bytes(int samples);

}  // namespace fur
