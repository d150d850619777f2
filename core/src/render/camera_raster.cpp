#include "render/camera_raster.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/geometric.hpp>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "common/random.hpp"
#include "mesh/depth_mesh.hpp"
#include "render/sample_layers.hpp"
#include "render/tile_bins.hpp"

namespace fur {
namespace {

constexpr std::string_view kStage = "rendering fur";
constexpr int kTile = TileBins::kTileSize;

float fraction(float v) { return v - std::floor(v); }

// One tile's samples, pixel after pixel; reused by a thread from tile to tile.
// A pixel's samples are placed when a ribbon piece first comes near it
// (`placed`), so that pixels no strand reaches cost nothing.
struct TileSamples {
  std::vector<float> x, y;
  std::vector<SampleLayers> layers;
  std::vector<std::uint8_t> placed;  // per pixel of the tile
};

class TileRaster {
 public:
  TileRaster(const StrandRibbons& ribbons, const DepthField& field, int samples, std::uint64_t seed, int tx,
             int ty)
      : ribbons_(ribbons), field_(field), samples_(samples), seed_(seed), tx_(tx), ty_(ty), x0_(tx * kTile),
        y0_(ty * kTile), x1_(std::min(x0_ + kTile, field.depth.width)),
        y1_(std::min(y0_ + kTile, field.depth.height)) {}

  // A tile that no segment reaches keeps the layer's empty pixels.
  void render(const TileBins& bins, TileSamples& tile, FurLayer& layer) const {
    const std::span<const std::uint32_t> segments = bins.segments(tx_, ty_);
    if (segments.empty()) return;
    const std::size_t size = static_cast<std::size_t>(kTile) * kTile * samples_;
    tile.x.resize(size), tile.y.resize(size), tile.layers.resize(size);
    tile.placed.assign(static_cast<std::size_t>(kTile) * kTile, 0);
    RibbonPoint points[StrandRibbons::kMaxPieces + 1];
    for (std::uint32_t segment : segments) {
      const int pieces = ribbons_.cut(segment, points);
      for (int i = 0; i < pieces; ++i) draw_piece(points[i], points[i + 1], layer.rgba.width, tile);
    }
    resolve(tile, layer);
  }

 private:
  int pixel_index(int x, int y) const { return (y - y0_) * kTile + (x - x0_); }

  // A Hammersley set of `samples` points a pixel, shifted at random per pixel
  // (Cranley-Patterson rotation): stratified in x and y, so edges get their
  // coverage with far less noise than independent jitter gives. Each sample
  // starts empty, closed below the object's surface. The positions depend on
  // the pixel alone, not on when it is placed.
  void place_samples(int x, int y, int width, TileSamples& tile) const {
    Random shift(static_cast<std::uint64_t>(y) * width + x, 4, seed_);
    const float shift_x = shift.uniform(), shift_y = shift.uniform();
    const std::size_t base = static_cast<std::size_t>(pixel_index(x, y)) * samples_;
    for (int s = 0; s < samples_; ++s) {
      const float sx = x + fraction((s + 0.5f) / samples_ + shift_x);
      const float sy = y + fraction(radical_inverse(2, s) + shift_y);
      tile.x[base + s] = sx, tile.y[base + s] = sy;
      // Roots sit on the surface: a hair's breadth of slack keeps them.
      tile.layers[base + s].reset(depth_mesh_height(field_.depth, field_.mask, sx, sy) - 1e-3f);
    }
  }

  // The straight piece a..b of a ribbon: the samples whose projection onto it
  // falls in [0, 1) (half open, so consecutive pieces share no sample) and
  // that lie within its interpolated radius of the centre line.
  void draw_piece(const RibbonPoint& a, const RibbonPoint& b, int width, TileSamples& tile) const {
    const glm::vec2 d = b.xy - a.xy;
    const float length2 = glm::dot(d, d);
    if (!(length2 > 1e-12f)) return;
    const float inverse_length2 = 1.0f / length2, inverse_length = std::sqrt(inverse_length2);
    const float reach = std::max(a.radius, b.radius);
    const int px0 = std::max(x0_, static_cast<int>(std::floor(std::min(a.xy.x, b.xy.x) - reach)));
    const int px1 = std::min(x1_ - 1, static_cast<int>(std::floor(std::max(a.xy.x, b.xy.x) + reach)));
    const int py0 = std::max(y0_, static_cast<int>(std::floor(std::min(a.xy.y, b.xy.y) - reach)));
    const int py1 = std::min(y1_ - 1, static_cast<int>(std::floor(std::max(a.xy.y, b.xy.y) + reach)));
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
        draw_pixel(a, b, d, length2, inverse_length2, static_cast<std::size_t>(pixel) * samples_, tile);
      }
  }

  // Two passes over the pixel's samples, a block at a time: the coverage test
  // alone (branch-free, so the compiler vectorises it), then the fragments of
  // the samples it found covered.
  void draw_pixel(const RibbonPoint& a, const RibbonPoint& b, glm::vec2 d, float length2, float inverse_length2,
                  std::size_t base, TileSamples& tile) const {
    const float dr = b.radius - a.radius;
    constexpr int kBlock = 16;
    for (int first = 0; first < samples_; first += kBlock) {
      const int count = std::min(kBlock, samples_ - first);
      const float* sx = &tile.x[base + first];
      const float* sy = &tile.y[base + first];
      float t[kBlock];
      unsigned covered = 0;
      for (int s = 0; s < count; ++s) {
        const float qx = sx[s] - a.xy.x, qy = sy[s] - a.xy.y;
        t[s] = (qx * d.x + qy * d.y) * inverse_length2;
        const float cross = qx * d.y - qy * d.x, radius = a.radius + t[s] * dr;
        const bool inside = t[s] >= 0.0f && t[s] < 1.0f && cross * cross < radius * radius * length2;
        covered |= static_cast<unsigned>(inside) << s;
      }
      while (covered != 0) {
        const int s = __builtin_ctz(covered);
        covered &= covered - 1;
        SampleLayers& layers = tile.layers[base + first + s];
        const float z = a.z + t[s] * (b.z - a.z);
        if (!layers.open_at(z)) continue;
        layers.add({z, a.alpha + t[s] * (b.alpha - a.alpha), a.color + t[s] * (b.color - a.color)});
      }
    }
  }

  // Per pixel: the mean of its samples, stored with straight alpha (pixels
  // never placed have no fragment and stay empty).
  void resolve(const TileSamples& tile, FurLayer& layer) const {
    for (int y = y0_; y < y1_; ++y)
      for (int x = x0_; x < x1_; ++x) {
        if (!tile.placed[pixel_index(x, y)]) continue;
        const std::size_t base = static_cast<std::size_t>(pixel_index(x, y)) * samples_;
        glm::vec3 color(0.0f);
        float alpha = 0.0f, depth = 0.0f;
        for (int s = 0; s < samples_; ++s) {
          const Fragment f = tile.layers[base + s].resolve();
          color += f.color, alpha += f.alpha, depth = std::max(depth, f.z);
        }
        const glm::vec3 straight = alpha > 0.0f ? color / alpha : glm::vec3(0.0f);
        alpha /= samples_;
        for (int c = 0; c < 3; ++c) layer.rgba.at(x, y, c) = straight[c];
        layer.rgba.at(x, y, 3) = alpha;
        layer.coverage.at(x, y) = alpha;
        layer.depth.at(x, y) = depth;
      }
  }

  const StrandRibbons& ribbons_;
  const DepthField& field_;
  const int samples_;
  const std::uint64_t seed_;
  const int tx_, ty_;
  const int x0_, y0_, x1_, y1_;  // the tile's pixels, x0 <= x < x1, y0 <= y < y1
};

}  // namespace

void rasterise_strands(const StrandRibbons& ribbons, const DepthField& field, int samples, std::uint64_t seed,
                       FurLayer& layer, const Progress& progress) {
  progress.report(kStage, 0.0);
  const TileBins bins(ribbons, layer.rgba.width, layer.rgba.height);
  tbb::enumerable_thread_specific<TileSamples> tiles;
  // A batch of tiles at a time, so that progress and cancel come often.
  const int count = bins.tiles_x() * bins.tiles_y(), batch = 64;
  for (int begin = 0; begin < count; begin += batch) {
    const int end = std::min(count, begin + batch);
    tbb::parallel_for(begin, end, [&](int tile) {
      // Once cancelled, the rest of the batch is skipped: report() throws after it.
      if (progress.cancelled()) return;
      TileRaster(ribbons, field, samples, seed, tile % bins.tiles_x(), tile / bins.tiles_x())
          .render(bins, tiles.local(), layer);
    });
    progress.report(kStage, static_cast<double>(end) / count);
  }
}

}  // namespace fur
