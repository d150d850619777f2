#include "render/tile_bins.hpp"

#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>

#include "common/debug_check.hpp"
#include "fur/error.hpp"

namespace fur {
namespace {

// The tiles a segment reaches, inclusive (empty when x0 > x1 or y0 > y1).
struct Reach {
  int x0, y0, x1, y1;
};

Reach reach_of(const StrandRibbons& ribbons, std::size_t segment, int tiles_x, int tiles_y) {
  if (!ribbons.visible(segment)) return {0, 0, -1, -1};
  const ScreenBounds b = ribbons.bounds(segment);
  const auto tile = [](float v, int count) {
    // Written so that NaN lands outside (on -1).
    const float t = std::floor(v / TileBins::kTileSize);
    return t >= 0.0f ? static_cast<int>(std::min(t, static_cast<float>(count))) : -1;
  };
  Reach r{std::max(tile(b.x0, tiles_x), 0), std::max(tile(b.y0, tiles_y), 0),
          std::min(tile(b.x1, tiles_x), tiles_x - 1), std::min(tile(b.y1, tiles_y), tiles_y - 1)};
  if (!(b.x1 >= 0.0f && b.y1 >= 0.0f)) r.x1 = -1;  // wholly left of or above the image, or NaN
  return r;
}

template <typename Visit>
void for_each_tile(const Reach& r, int tiles_x, Visit&& visit) {
  FUR_DCHECK(r.x0 >= 0 && r.y0 >= 0 && r.x1 < tiles_x);
  for (int ty = r.y0; ty <= r.y1; ++ty)
    for (int tx = r.x0; tx <= r.x1; ++tx) visit(static_cast<std::size_t>(ty) * tiles_x + tx);
}

// Segments are binned in this many chunks, each counting for itself, so that
// no two threads write one counter and the bins fill in segment order.
constexpr std::size_t kChunks = 64;

}  // namespace

TileBins::TileBins(const StrandRibbons& ribbons, int width, int height)
    : tiles_x_((width + kTileSize - 1) / kTileSize), tiles_y_((height + kTileSize - 1) / kTileSize) {
  const std::size_t segments = ribbons.segment_count();
  if (segments > UINT32_MAX) throw Error("renderer: too many strand segments");
  const std::size_t tiles = static_cast<std::size_t>(tiles_x_) * tiles_y_;
  const std::size_t chunk = (segments + kChunks - 1) / kChunks;

  // Each pass finds a segment's tiles again rather than keeping them: on a
  // fresh page, memory costs more than the few loads that find them.
  std::vector<std::size_t> counts(kChunks * tiles, 0);  // chunk after chunk
  tbb::parallel_for(std::size_t(0), kChunks, [&](std::size_t c) {
    std::size_t* count = &counts[c * tiles];
    for (std::size_t s = c * chunk; s < std::min(segments, (c + 1) * chunk); ++s)
      for_each_tile(reach_of(ribbons, s, tiles_x_, tiles_y_), tiles_x_, [&](std::size_t t) { ++count[t]; });
  });

  // Where each chunk's part of each tile's bin starts.
  offsets_.assign(tiles + 1, 0);
  std::size_t at = 0;
  for (std::size_t t = 0; t < tiles; ++t) {
    offsets_[t] = at;
    for (std::size_t c = 0; c < kChunks; ++c) {
      const std::size_t n = counts[c * tiles + t];
      counts[c * tiles + t] = at;
      at += n;
    }
  }
  offsets_[tiles] = at;

  segments_.resize(at);
  tbb::parallel_for(std::size_t(0), kChunks, [&](std::size_t c) {
    std::size_t* next = &counts[c * tiles];
    for (std::size_t s = c * chunk; s < std::min(segments, (c + 1) * chunk); ++s)
      for_each_tile(reach_of(ribbons, s, tiles_x_, tiles_y_), tiles_x_,
                    [&](std::size_t t) { segments_[next[t]++] = static_cast<std::uint32_t>(s); });
  });
}

}  // namespace fur
