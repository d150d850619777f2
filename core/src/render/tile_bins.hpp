#pragma once
// The strand segments sorted into the screen's tiles, so that each tile is
// rasterised on its own (by any thread, in any order) from the few segments
// that reach it. A tile keeps them in segment order: the camera's compositor
// sorts each pixel's fragments by depth anyway, and segments in the order
// they are stored read the strands' points and colours nearly in sequence,
// where depth order scattered those reads over the whole fur.

#include <cstdint>
#include <span>
#include <vector>

#include "common/debug_check.hpp"
#include "fur/bulk_memory.hpp"
#include "render/strand_ribbons.hpp"

namespace fur {

class TileBins {
 public:
  static constexpr int kTileSize = 32;  // pixels a side

  // Bins every visible segment of `ribbons` into the tiles of a width x height
  // image its bounds overlap. Same result whatever the thread count.
  TileBins(const StrandRibbons& ribbons, int width, int height);

  int tiles_x() const { return tiles_x_; }
  int tiles_y() const { return tiles_y_; }
  // Segments reaching tile (tx, ty), in increasing index.
  std::span<const std::uint32_t> segments(int tx, int ty) const {
    FUR_DCHECK(tx >= 0 && tx < tiles_x_ && ty >= 0 && ty < tiles_y_);
    const std::size_t tile = static_cast<std::size_t>(ty) * tiles_x_ + tx;
    return {segments_.data() + offsets_[tile], segments_.data() + offsets_[tile + 1]};
  }

 private:
  int tiles_x_, tiles_y_;
  std::vector<std::size_t> offsets_;  // per tile, then the end
  BulkVector<std::uint32_t> segments_;
};

}  // namespace fur
