#include "render/camera_raster.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include <glm/geometric.hpp>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "common/counting_sort.hpp"
#include "common/random.hpp"
#include "fur/error.hpp"
#include "mesh/depth_mesh.hpp"
#include "render/piece_cover.hpp"
#include "render/pixel_fragments.hpp"
#include "render/tile_bins.hpp"

namespace fur {
namespace {

constexpr std::string_view kStage = "rendering fur";
constexpr int kTile = TileBins::kTileSize;

float fraction(float v) { return v - std::floor(v); }

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// A pixel's samples are placed when a ribbon piece first comes near it
// (`placed`), so that pixels no strand reaches cost nothing; the fragments of
// the tile's pixels are kept in one array in the order they came, then
// grouped by pixel (in that order) to be composited. Reused by a thread from
// tile to tile.
template <int kWords>
struct TileScratch {
  std::vector<float> x, y, floor;    // per sample: position, surface height under it
  std::vector<std::uint8_t> placed;  // per pixel
  std::vector<PixelFragment<kWords>> fragments;
  std::vector<std::uint32_t> starts;  // per pixel, then the end: where its fragments start in `order`
  std::vector<std::uint32_t> order;   // fragments' indices, pixel by pixel
  PixelCompositor compositor;
};

// The most fragments a tile keeps at once; denser tiles are drawn in bands of
// fewer rows, so that memory stays bounded however dense the fur.
constexpr std::size_t kMaxFragments = std::size_t(1) << 18;

template <int kWords>
class TileRaster {
 public:
  TileRaster(const StrandRibbons& ribbons, const DepthField& field, int samples, std::uint64_t seed, int tx,
             int ty)
      : ribbons_(ribbons), field_(field), samples_(samples), lanes_(cover_padded(samples)), seed_(seed),
        tx_(tx), ty_(ty), x0_(tx * kTile), y0_(ty * kTile), x1_(std::min(x0_ + kTile, field.depth.width)),
        y1_(std::min(y0_ + kTile, field.depth.height)) {}

  // A tile that no segment reaches keeps the layer's empty pixels. The rows
  // are drawn in bands, halved while a band holds too many fragments; a
  // pixel's fragments are the same whatever the band.
  void render(const TileBins& bins, TileScratch<kWords>& tile, FurLayer& layer) const {
    const std::span<const std::uint32_t> segments = bins.segments(tx_, ty_);
    if (segments.empty()) return;
    const std::size_t pixels = static_cast<std::size_t>(kTile) * kTile;
    tile.x.resize(pixels * lanes_), tile.y.resize(pixels * lanes_), tile.floor.resize(pixels * lanes_);
    tile.placed.assign(pixels, 0);
    tile.fragments.reserve(kMaxFragments);
    int rows = kTile;
    for (int band = y0_; band < y1_;) {
      const int band_end = std::min(y1_, band + rows);
      if (!draw_band(segments, band, band_end, layer.rgba.width, tile) && rows > 1) {
        rows /= 2;
        continue;
      }
      resolve(band, band_end, tile, layer);
      band = band_end;
    }
  }

 private:
  int pixel_index(int x, int y) const { return (y - y0_) * kTile + (x - x0_); }

  // Every piece of the segments over rows [band, band_end): false when that
  // made more than kMaxFragments.
  bool draw_band(std::span<const std::uint32_t> segments, int band, int band_end, int width,
                 TileScratch<kWords>& tile) const {
    tile.fragments.clear();
    RibbonPoint points[StrandRibbons::kMaxPieces + 1];
    for (std::uint32_t segment : segments) {
      const int pieces = ribbons_.cut(segment, points);
      for (int i = 0; i < pieces; ++i) draw_piece(points[i], points[i + 1], band, band_end, width, tile);
      if (tile.fragments.size() > kMaxFragments) return false;
    }
    return true;
  }

  // A Hammersley set of `samples` points a pixel: stratified in x and y, so
  // edges get their coverage with far less noise than independent jitter
  // gives. Randomised per pixel: for a power of two N = 2^m samples (the
  // points are then a (0, m, 2)-net: every box of the pixel 2^-a by 2^-b
  // with a + b = m holds one) by a random digital shift of both coordinates'
  // m binary digits and a random offset within the finest cell, which keeps
  // the net; for other counts by a random toroidal shift (Cranley-Patterson
  // rotation). The positions depend on the pixel alone, not on when it is placed.
  void place_samples(int x, int y, int width, TileScratch<kWords>& tile) const {
    Random random(static_cast<std::uint64_t>(y) * width + x, 4, seed_);
    const float shift_x = random.uniform(), shift_y = random.uniform();
    const bool net = std::has_single_bit(static_cast<unsigned>(samples_));
    const unsigned n = static_cast<unsigned>(samples_);
    const unsigned flip_x = static_cast<unsigned>(shift_x * n) & (n - 1), flip_y = static_cast<unsigned>(shift_y * n) & (n - 1);
    const float offset_x = fraction(shift_x * n), offset_y = fraction(shift_y * n);
    const std::size_t base = static_cast<std::size_t>(pixel_index(x, y)) * lanes_;
    // The lanes past the samples lie nowhere: no piece covers a NaN.
    for (int s = samples_; s < lanes_; ++s) tile.x[base + s] = tile.y[base + s] = tile.floor[base + s] = kNaN;
    for (int s = 0; s < samples_; ++s) {
      float u, v;
      if (net) {
        const unsigned ys = static_cast<unsigned>(radical_inverse(2, s) * n);  // s's m bits reversed
        u = ((static_cast<unsigned>(s) ^ flip_x) + offset_x) / n;
        v = ((ys ^ flip_y) + offset_y) / n;
      } else {
        u = fraction((s + 0.5f) / samples_ + shift_x);
        v = fraction(radical_inverse(2, s) + shift_y);
      }
      // (the offset's rounding must not carry a sample into the next pixel)
      const float sx = x + std::min(u, 0x1.fffffep-1f), sy = y + std::min(v, 0x1.fffffep-1f);
      tile.x[base + s] = sx, tile.y[base + s] = sy;
      // Roots sit on the surface: a hair's breadth of slack keeps them.
      tile.floor[base + s] = depth_mesh_height(field_.depth, field_.mask, sx, sy) - 1e-3f;
    }
  }

  // The straight piece a..b of a ribbon over the pixels of rows [band,
  // band_end) it may reach.
  void draw_piece(const RibbonPoint& a, const RibbonPoint& b, int band, int band_end, int width,
                  TileScratch<kWords>& tile) const {
    const glm::vec2 d = b.xy - a.xy;
    const float length2 = glm::dot(d, d);
    if (!(length2 > 1e-12f)) return;
    const float inverse_length2 = 1.0f / length2, inverse_length = std::sqrt(inverse_length2);
    const float reach = std::max(a.radius, b.radius);
    const int px0 = std::max(x0_, static_cast<int>(std::floor(std::min(a.xy.x, b.xy.x) - reach)));
    const int px1 = std::min(x1_ - 1, static_cast<int>(std::floor(std::max(a.xy.x, b.xy.x) + reach)));
    const int py0 = std::max(band, static_cast<int>(std::floor(std::min(a.xy.y, b.xy.y) - reach)));
    const int py1 = std::min(band_end - 1, static_cast<int>(std::floor(std::max(a.xy.y, b.xy.y) + reach)));
    // A pixel's samples lie within sqrt(1/2) of its centre.
    constexpr float kHalfDiagonal = 0.70711f;
    for (int py = py0; py <= py1; ++py)
      for (int px = px0; px <= px1; ++px) {
        const glm::vec2 centre = glm::vec2(px + 0.5f, py + 0.5f) - a.xy;
        const float along = glm::dot(centre, d) * inverse_length, across = (centre.x * d.y - centre.y * d.x) * inverse_length;
        if (std::abs(across) > reach + kHalfDiagonal || along < -kHalfDiagonal ||
            along * inverse_length > 1.0f + kHalfDiagonal * inverse_length)
          continue;
        const int pixel = pixel_index(px, py);
        if (!tile.placed[pixel]) place_samples(px, py, width, tile), tile.placed[pixel] = 1;
        draw_pixel(a, b, d, inverse_length2, pixel, tile);
      }
  }

  // The piece's fragment in one pixel: the samples it covers (cover_samples),
  // with its height, opacity and colour where they lie on average along it.
  void draw_pixel(const RibbonPoint& a, const RibbonPoint& b, glm::vec2 d, float inverse_length2, int pixel,
                  TileScratch<kWords>& tile) const {
    const std::size_t base = static_cast<std::size_t>(pixel) * lanes_;
    const PieceTest piece{a.xy, d, inverse_length2, a.radius, b.radius - a.radius, a.z, b.z - a.z};
    PixelFragment<kWords> f;
    const PieceCover cover =
        cover_samples(piece, &tile.x[base], &tile.y[base], &tile.floor[base], lanes_, f.covers.words);
    if (cover.count == 0) return;
    const float t = cover.t_sum / static_cast<float>(cover.count);
    f.z = a.z + t * piece.dz;
    f.alpha = a.alpha + t * (b.alpha - a.alpha);
    f.color = a.color + t * (b.color - a.color);
    f.pixel = static_cast<std::uint16_t>(pixel);
    tile.fragments.push_back(f);
  }

  // Per pixel of rows [band, band_end): its fragments composited, stored
  // with straight alpha (pixels without any stay empty).
  void resolve(int band, int band_end, TileScratch<kWords>& tile, FurLayer& layer) const {
    group_by_pixel(tile);
    for (int y = band; y < band_end; ++y)
      for (int x = x0_; x < x1_; ++x) {
        const int pixel = pixel_index(x, y);
        const std::uint32_t begin = tile.starts[pixel], end = tile.starts[pixel + 1];
        if (begin == end) continue;
        const std::uint32_t* indices = tile.order.data() + begin;
        const PixelValue v = tile.compositor.template composite<kWords>(
            end - begin, [&](std::size_t i) -> const PixelFragment<kWords>& { return tile.fragments[indices[i]]; },
            samples_);
        const glm::vec3 straight = v.alpha > 0.0f ? v.color / v.alpha : glm::vec3(0.0f);
        for (int c = 0; c < 3; ++c) layer.rgba.at(x, y, c) = straight[c];
        layer.rgba.at(x, y, 3) = v.alpha;
        layer.coverage.at(x, y) = v.alpha;
        layer.depth.at(x, y) = v.z;
      }
  }

  // The fragments grouped by pixel, keeping their order within each.
  static void group_by_pixel(TileScratch<kWords>& tile) {
    const std::size_t pixels = static_cast<std::size_t>(kTile) * kTile;
    counting_order(tile.fragments.size(), pixels, [&](std::size_t i) { return tile.fragments[i].pixel; },
                   tile.starts, tile.order);
  }

  const StrandRibbons& ribbons_;
  const DepthField& field_;
  const int samples_;
  const int lanes_;  // samples_ rounded up to cover_samples' groups: a pixel's stride in the sample arrays
  const std::uint64_t seed_;
  const int tx_, ty_;
  const int x0_, y0_, x1_, y1_;  // the tile's pixels, x0 <= x < x1, y0 <= y < y1
};

// Every tile, a batch at a time so that progress and cancel come often.
template <int kWords>
void rasterise_tiles(const StrandRibbons& ribbons, const DepthField& field, int samples, std::uint64_t seed,
                     const TileBins& bins, FurLayer& layer, const Progress& progress) {
  tbb::enumerable_thread_specific<TileScratch<kWords>> scratch;
  const int count = bins.tiles_x() * bins.tiles_y(), batch = 64;
  for (int begin = 0; begin < count; begin += batch) {
    const int end = std::min(count, begin + batch);
    tbb::parallel_for(begin, end, [&](int tile) {
      // Once cancelled, the rest of the batch is skipped: report() throws after it.
      if (progress.cancelled()) return;
      TileRaster<kWords>(ribbons, field, samples, seed, tile % bins.tiles_x(), tile / bins.tiles_x())
          .render(bins, scratch.local(), layer);
    });
    progress.report(kStage, static_cast<double>(end) / count);
  }
}

}  // namespace

void rasterise_strands(const StrandRibbons& ribbons, const DepthField& field, int samples, std::uint64_t seed,
                       FurLayer& layer, const Progress& progress) {
  if (samples < 1 || samples > kMaxCameraSamples) throw Error("renderer: camera samples must be 1 to 256 a pixel");
  progress.report(kStage, 0.0);
  const TileBins bins(ribbons, layer.rgba.width, layer.rgba.height);
  if (samples <= SampleMask<1>::kMaxSamples)
    rasterise_tiles<1>(ribbons, field, samples, seed, bins, layer, progress);
  else
    rasterise_tiles<kMaxCameraSamples / 64>(ribbons, field, samples, seed, bins, layer, progress);
}

std::uint64_t raster_thread_bytes(int samples) {
  const std::uint64_t pixels = std::uint64_t(kTile) * kTile;
  const std::uint64_t fragment =
      samples <= SampleMask<1>::kMaxSamples ? sizeof(PixelFragment<1>) : sizeof(PixelFragment<kMaxCameraSamples / 64>);
  // Per pixel its samples' lanes and bookkeeping; the fragments and their
  // order by pixel, the fragments' array up to twice kMaxFragments when the
  // band's last segment overflows it.
  return pixels * (cover_padded(samples) * 3 * sizeof(float) + 1 + sizeof(std::uint32_t)) +
         2 * kMaxFragments * (fragment + sizeof(std::uint32_t));
}

}  // namespace fur
