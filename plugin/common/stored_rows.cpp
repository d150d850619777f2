#include "stored_rows.hpp"

#include <tbb/parallel_for.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <vector>

namespace fur::plugin {
namespace {

constexpr int kTileSize = 64;  // GIMP's tiles: a strip is one row of them

bool all_zero(const std::byte* begin, const std::byte* end) {
  return std::all_of(begin, end, [](std::byte b) { return b == std::byte{0}; });
}

// Whether the tile of the strip that starts at column x holds only zeros.
bool empty_tile(const std::vector<std::byte>& strip, std::size_t row_bytes, int rows, int x, int width,
                std::size_t pixel_bytes) {
  const std::size_t begin = x * pixel_bytes, end = std::min(x + kTileSize, width) * pixel_bytes;
  for (int r = 0; r < rows; ++r)
    if (!all_zero(&strip[r * row_bytes + begin], &strip[r * row_bytes + end])) return false;
  return true;
}

// Sends the strip's tiles that are not all zero, in runs of neighbours.
void send_strip(GeglBuffer* buffer, const StoredLayout& layout, const std::vector<std::byte>& strip,
                int top, int rows, int width) {
  const std::size_t pixel_bytes = layout.bytes_per_pixel(), row_bytes = pixel_bytes * width;
  auto empty = [&](int x) { return empty_tile(strip, row_bytes, rows, x, width, pixel_bytes); };
  for (int x = 0; x < width;) {
    if (empty(x)) {
      x += kTileSize;
      continue;
    }
    int end = x + kTileSize;
    while (end < width && !empty(end)) end += kTileSize;
    const GeglRectangle run = {x, top, std::min(end, width) - x, rows};
    gegl_buffer_set(buffer, &run, 0, layout.format, &strip[x * pixel_bytes], static_cast<gint>(row_bytes));
    x = end;
  }
}

// GEGL keeps every tile it fetched or was given in its cache: for a pass that
// visits each tile once, that is only fresh memory to fault in, page by page,
// which took as long as the transfer itself (a float photo of 12 megapixels
// read in 0.56 s with the cache, 0.26 s without; writing dense 8-bit fur took
// 7,200 page faults and 0.14 s of the plug-in's time with it, 4 and 0.09 s
// without). With no cache while reading or writing, each tile's memory is
// reused for the next, and a written tile goes to GIMP when it is released.
class NoTileCache {
 public:
  NoTileCache() {
    g_object_get(gegl_config(), "tile-cache-size", &size_, nullptr);
    g_object_set(gegl_config(), "tile-cache-size", guint64(0), nullptr);
  }
  ~NoTileCache() { g_object_set(gegl_config(), "tile-cache-size", size_, nullptr); }
  NoTileCache(const NoTileCache&) = delete;
  NoTileCache& operator=(const NoTileCache&) = delete;

 private:
  guint64 size_ = 0;
};

}  // namespace

void read_stored_rows(const DrawablePixels& drawable, const StoredLayout& layout, CanvasSize canvas,
                      const CanvasRect& region, const StoredRowReader& read) {
  const CanvasRect on_canvas = intersection(drawable.on_canvas(canvas), region);
  if (on_canvas.empty()) return;
  const CanvasRect& placement = drawable.placement();
  const std::size_t row_bytes = layout.bytes_per_pixel() * on_canvas.width;
  std::vector<std::byte> strip(row_bytes * kTileSize);
  const NoTileCache no_cache;
  for (int top = on_canvas.y; top < on_canvas.y + on_canvas.height; top += kTileSize) {
    const int rows = std::min(kTileSize, on_canvas.y + on_canvas.height - top);
    const GeglRectangle in_drawable = {on_canvas.x - placement.x, top - placement.y, on_canvas.width, rows};
    gegl_buffer_get(drawable.buffer(), &in_drawable, 1.0, layout.format, strip.data(),
                    static_cast<gint>(row_bytes), GEGL_ABYSS_NONE);
    tbb::parallel_for(0, rows, [&](int r) { read(on_canvas.x, top + r, &strip[r * row_bytes], on_canvas.width); });
  }
}

// Two strips in turn: while this thread sends one to GIMP (GEGL's buffer is
// written from one thread), the other threads encode the next, so that the
// encoding hides behind the transfer.
void write_new_drawable(const DrawablePixels& drawable, const StoredLayout& layout,
                        const StoredRowWriter& write) {
  const int width = drawable.placement().width, height = drawable.placement().height;
  const std::size_t row_bytes = layout.bytes_per_pixel() * width;
  std::vector<std::byte> strips[2] = {std::vector<std::byte>(row_bytes * kTileSize),
                                      std::vector<std::byte>(row_bytes * kTileSize)};
  auto encode = [&](int top, std::vector<std::byte>& strip) {
    const int rows = std::min(kTileSize, height - top);
    tbb::parallel_for(0, rows, [&](int r) { write(top + r, &strip[r * row_bytes]); });
  };
  const NoTileCache no_cache;
  if (height > 0) encode(0, strips[0]);
  for (int top = 0, k = 0; top < height; top += kTileSize, k ^= 1) {
    const int rows = std::min(kTileSize, height - top), next = top + kTileSize;
    tbb::task_group encoding;
    if (next < height) encoding.run([&, next, k] { encode(next, strips[k ^ 1]); });
    send_strip(drawable.buffer(), layout, strips[k], top, rows, width);
    encoding.wait();
  }
  gegl_buffer_flush(drawable.buffer());  // the last tiles to GIMP
}

}  // namespace fur::plugin
