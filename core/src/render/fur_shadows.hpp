#pragma once
// Soft self-shadowing of fur: one opacity shadow map per light (Kim and
// Neumann 2001, "Opacity shadow maps"; the thesis used deep shadow maps), with
// the slices fitted to the fur each texel sees (as in Yuksel and Keyser 2008,
// "Deep opacity maps"), and the object's surface as an opaque occluder. The
// renderer shades every strand point once per light, so the maps are built
// once and then only read, from any number of threads.

#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

#include "common/bulk_array.hpp"
#include "fur/depth.hpp"
#include "fur/lights.hpp"
#include "fur/progress.hpp"
#include "fur/strands.hpp"
#include "render/light_shadow_map.hpp"

namespace fur {

// How finely each light's map is drawn: by the light's share of the energy
// (dim lights get coarser maps, render/shadow/light_detail.hpp), or every
// map at the full resolution (for comparisons).
enum class ShadowDetail { by_light_energy, full };

class FurShadows {
 public:
  // `resolution`: texels along the longer side of every light's map
  // (shadowmap_resolution, 256..4096), capped so that all maps together take
  // at most 256 MiB (with 65 lights about 254 texels a side), one map at most
  // 2^21 texels (about 1448 a side), and no texel is smaller than half a
  // pixel. Where texels are wider than the strands' spacing, strands rooted
  // within a texel of each other are splatted as their mean strand.
  // `detail`: by_light_energy gives that resolution to the strongest lights
  // (those carrying half of the lights' luminance, each at least a twentieth
  // of it) and maps with texels twice as wide to the others.
  // `deep`: true = semi-transparent fur (soft shadows), false = opaque fur
  // (a strand blocks all the light of the part of a texel it covers).
  // Progress is reported per batch of lights built at once (as many as there
  // are cores); cancel honoured (Progress::report throws fur::Cancelled).
  // Throws fur::Error for a depth and mask of different sizes and for
  // non-finite strand points.
  FurShadows(const Strands& strands, const DepthField& field, const std::vector<DirectionalLight>& lights,
             int resolution, bool deep, const Progress& progress = {},
             ShadowDetail detail = ShadowDetail::by_light_energy);

  // Bytes the maps for `lights` lights at `resolution` hold at most, with the
  // scratch of building them `threads` at a time, under the caps above: what
  // a job's memory estimate counts before any strand is grown (every map
  // counted at the full resolution, which dim lights' maps stay under).
  static std::size_t memory_bound(int resolution, std::size_t lights, int threads);

  std::size_t light_count() const { return maps_.size(); }

  // Fraction in [0, 1] of light `light` (< light_count()) reaching world point
  // p through the fur and past the object's surface. Points outside the map
  // are lit.
  float transmittance(std::size_t light, const glm::vec3& p) const { return maps_[light].transmittance(p); }
  // The same without SSE, for tests.
  float transmittance_portable(std::size_t light, const glm::vec3& p) const {
    return maps_[light].transmittance_portable(p);
  }

  // The resolution the maps were built at after the caps, and the memory they
  // hold, for reports and tests.
  int effective_resolution() const { return effective_resolution_; }
  // The width (px) of a texel of light `light`'s map.
  float texel_size(std::size_t light) const { return texels_[light]; }
  std::size_t bytes() const { return cells_.size() * sizeof(LightShadowMap::Cell); }

 private:
  std::vector<LightShadowMap> maps_;  // they point into cells_
  // All maps' cells in one allocation, each map filling its own part. Bulk
  // memory, aligned so that a cell is one cache line: first touching the maps
  // a 4 KiB page at a time cost a quarter of their build on the reference machine.
  BulkArray<LightShadowMap::Cell> cells_;
  std::vector<float> texels_;  // per light
  int effective_resolution_ = 0;
};

}  // namespace fur
