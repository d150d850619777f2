#include "render/fur_shadows.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string_view>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "fur/error.hpp"
#include "render/shadow/cell_bake.hpp"
#include "render/shadow/fur_splat.hpp"
#include "render/shadow/light_detail.hpp"
#include "render/shadow/map_placement.hpp"
#include "render/shadow/scene_summary.hpp"
#include "render/shadow/strand_merge.hpp"
#include "render/shadow/surface_map.hpp"
#include "render/shadow/workspace.hpp"

namespace fur {
namespace {

using namespace shadow;

constexpr std::string_view kStage = "shadowing fur";

// The build in order: the scene summarised once (shadow/scene_summary), then
// per light its map placed (shadow/map_placement), the surface drawn in
// (shadow/surface_map), the fur splatted into slices fitted to it
// (shadow/strand_merge, shadow/fur_splat) and the cells baked for lookups
// (shadow/cell_bake).

// Caps on the maps' size. A map keeps 64 bytes a texel (its cell). All maps together may take 256 MiB:
// with the 65 lights of a photo about 254 texels a side, 4 px texels on a
// 1024 px photo, fine for shadows that 65 lights blur anyway. One light alone
// may take 2^21 texels (1448 a side).
constexpr double kMaxMapBytes = 256.0 * (1 << 20);
constexpr double kBytesPerTexel = sizeof(LightShadowMap::Cell);
constexpr double kMaxTexelsPerLight = double(1 << 21);
// Building a map takes this much scratch memory a texel (kept per thread);
// maps are built as many at once as the cores and this memory allow.
constexpr std::size_t kBuildBytesPerTexel = 100;
constexpr std::size_t kMaxBuildBytes = std::size_t(512) << 20;

void build_light_map(LightShadowMap& map, const Placement& placement, const SplatStrands& fur,
                     const SceneSummary& summary, bool deep, Workspace& work) {
  if (map.cell_count() == 0) return;
  nearest_surface(map, summary.surface, work.projected_surface, work.nearest_surface);
  set_surface_limits(map, work.nearest_surface, placement.texel, work.surface_limits);
  const FurOptics optics{deep, placement.texel};
  fit_slices(map, fur, optics, placement.min_slice_width, work);
  splat_fur(map, fur, optics, work);
  to_light(work.planes);
  // A point's neighbouring segments on its own strand sit half a segment away:
  // looking that much further toward the light leaves them out.
  bake_cells(map, work, placement, 0.5f * summary.mean_segment_length);
}

int capped_resolution(int resolution, std::size_t lights) {
  const double per_light =
      std::min(kMaxTexelsPerLight, kMaxMapBytes / kBytesPerTexel / double(std::max<std::size_t>(lights, 1)));
  return std::max(1, std::min(resolution, static_cast<int>(std::sqrt(per_light))));
}

// Texels of one map at most: `resolution` along its longer side, with a
// margin of one texel each way (map_placement.cpp).
std::size_t texels_at_most(int resolution) { return std::size_t(resolution + 2) * (resolution + 2); }

// How many maps to build at once: one a thread, within the memory for building.
std::size_t maps_at_once(int resolution, int threads) {
  const std::size_t by_memory =
      std::max<std::size_t>(1, kMaxBuildBytes / (texels_at_most(resolution) * kBuildBytesPerTexel));
  return std::min<std::size_t>(by_memory, std::max(1, threads));
}

// The strands each map is splatted from: every full-resolution map from one
// set merged at the finest of their texels, every coarser map from a second
// set merged at the finest of theirs, so that a dim light's map walks about
// kDimTexelFactor^2 fewer strands.
struct SplatSets {
  SplatStrands full, dim;
};

SplatSets splat_sets(const Strands& strands, const SceneSummary& summary, const std::vector<Placement>& placements,
                     const std::vector<std::uint8_t>& full_detail) {
  float finest[2] = {kInfinity, kInfinity};  // of the dim maps, of the full ones
  for (std::size_t l = 0; l < placements.size(); ++l)
    finest[full_detail[l]] = std::min(finest[full_detail[l]], placements[l].texel);
  // A set no map splats stays the strands as they are, costing nothing.
  const auto merged_at = [&](float texel) {
    return texel == kInfinity ? SplatStrands{strands, {}, {}} : splat_strands(strands, summary, kMergeCellTexels * texel);
  };
  return {merged_at(finest[1]), merged_at(finest[0])};
}

}  // namespace

std::size_t FurShadows::memory_bound(int resolution, std::size_t lights, int threads) {
  if (lights == 0 || resolution < 1) return 0;
  const int side = capped_resolution(resolution, lights);
  const std::size_t texels = texels_at_most(side);
  const std::size_t building = std::min(lights, maps_at_once(side, threads)) * texels * kBuildBytesPerTexel;
  return lights * texels * sizeof(LightShadowMap::Cell) + building;
}

FurShadows::FurShadows(const Strands& strands, const DepthField& field, const std::vector<DirectionalLight>& lights,
                       int resolution, bool deep, const Progress& progress, ShadowDetail detail) {
  progress.report(kStage, 0.0);
  if (lights.empty()) return;
  if (resolution < 1) throw Error("fur shadows: the shadow map resolution must be positive");
  effective_resolution_ = capped_resolution(resolution, lights.size());
  const SceneSummary summary = summarise_scene(strands, field);
  const std::vector<std::uint8_t> full_detail = detail == ShadowDetail::full
                                                    ? std::vector<std::uint8_t>(lights.size(), 1)
                                                    : full_detail_lights(lights);
  const int dim_resolution = std::max(1, (effective_resolution_ + kDimTexelFactor - 1) / kDimTexelFactor);
  maps_.resize(lights.size());
  std::vector<Placement> placements(lights.size());
  for (std::size_t l = 0; l < lights.size(); ++l)
    placements[l] = place_map(maps_[l], light_frame(lights[l].direction), summary,
                              full_detail[l] ? effective_resolution_ : dim_resolution);
  for (const Placement& placement : placements) texels_.push_back(placement.texel);
  // All maps' cells in one allocation.
  std::size_t cell_count = 0;
  for (const LightShadowMap& map : maps_) cell_count += map.cell_count();
  cells_ = BulkArray<LightShadowMap::Cell>(cell_count);
  cell_count = 0;
  for (LightShadowMap& map : maps_) map.cells = cells_.data() + cell_count, cell_count += map.cell_count();
  const SplatSets fur = splat_sets(strands, summary, placements, full_detail);

  tbb::enumerable_thread_specific<Workspace> workspaces;
  // A thread builds one map at a time in its own workspace. Where memory
  // allows a workspace for every thread, a batch holds a few maps a thread,
  // so that a thread done with a dim (cheap) map takes the next rather than
  // waiting for the other's full one; else it holds as many maps as fit.
  const int threads = tbb::this_task_arena::max_concurrency();
  const std::size_t at_once = maps_at_once(effective_resolution_, threads);
  const std::size_t batch = at_once == static_cast<std::size_t>(std::max(1, threads)) ? 4 * at_once : at_once;
  for (std::size_t begin = 0; begin < lights.size(); begin += batch) {
    const std::size_t end = std::min(lights.size(), begin + batch);
    tbb::parallel_for(begin, end, [&](std::size_t l) {
      build_light_map(maps_[l], placements[l], full_detail[l] ? fur.full : fur.dim, summary, deep, workspaces.local());
    });
    progress.report(kStage, static_cast<double>(end) / lights.size());
  }
}

}  // namespace fur
