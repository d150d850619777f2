// grow_fur: roots on the surface, a shape for each, the strand arrays.

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>

#include "common/mask_spans.hpp"
#include "common/memory.hpp"
#include "fur/error.hpp"
#include "fur/grow.hpp"
#include "fur/scale.hpp"
#include "grow/roots.hpp"
#include "grow/strand_shape.hpp"

namespace fur {
namespace {

constexpr std::string_view kStage = "growing fur";
constexpr std::size_t kBytesPerPoint = sizeof(glm::vec4) + sizeof(float);
// Embree indexes curve points with 32-bit numbers.
constexpr std::uint64_t kMaxPoints = std::uint64_t(1) << 32;

void check_map(const Image& map, const Image& depth, const char* name, int channels) {
  if (map.empty()) return;
  if (!map.same_size(depth))
    throw Error(std::string("the ") + name + " map is " + std::to_string(map.width) + "x" +
                std::to_string(map.height) + " but the image is " + std::to_string(depth.width) +
                "x" + std::to_string(depth.height) + "; it must be the same size");
  if (map.channels != channels)
    throw Error(std::string("the ") + name + " map must have " + std::to_string(channels) + " channel(s)");
}

RootDensity root_density(const DepthField& field, const FurMaps& maps, const GrowSettings& s) {
  const Scale scale = Scale::of_image(field.depth.width, field.depth.height);
  return {field.mask, maps.density.empty() ? nullptr : &maps.density,
          scale.per_square_pixel(s.hair_density), s.z_coef, static_cast<std::uint32_t>(s.seed)};
}

// The quads [begin, end) of one quad row that touch a pixel of the mask: a
// quad whose four pixels are all outside has d_m = 0 (eq. 4.13) and no strand.
// Skipping the rest of the row changes nothing but the time: on a photo whose
// object covers a third of the frame most quads are outside.
using QuadSpan = RowSpan;

std::vector<QuadSpan> quad_spans(const Image& mask) {
  const int quads_x = mask.width - 1, quads_y = mask.height - 1;
  const std::vector<RowSpan> pixel_rows = masked_row_spans(mask);
  std::vector<QuadSpan> spans(std::max(quads_y, 0));
  for (int qy = 0; qy < quads_y; ++qy) {
    const RowSpan& a = pixel_rows[qy];
    const RowSpan& b = pixel_rows[qy + 1];
    if (a.empty() && b.empty()) continue;
    const int first = std::min(a.empty() ? b.begin : a.begin, b.empty() ? a.begin : b.begin);
    const int last = std::max(a.empty() ? b.end : a.end, b.empty() ? a.end : b.end);
    // Quad qx holds pixels qx and qx + 1.
    spans[qy] = {std::max(first - 1, 0), std::min(last, quads_x)};
  }
  return spans;
}

// A triangle with strands: quad qx of its row, which half, how many. At the
// default density a strand falls on one pixel triangle in tens, so growing
// walks these lists rather than counting every triangle a second time.
struct RootedTriangle {
  int qx;
  int half;
  std::uint32_t strands;
};

// Per row of pixel quads, its triangles with strands, left to right.
using RootedRows = std::vector<std::vector<RootedTriangle>>;

RootedRows rooted_triangles(const DepthField& field, const std::vector<QuadSpan>& spans,
                            const RootDensity& density) {
  RootedRows rows(spans.size());
  tbb::parallel_for(0, static_cast<int>(spans.size()), [&](int qy) {
    for (int qx = spans[qy].begin; qx < spans[qy].end; ++qx)
      for (int half = 0; half < 2; ++half) {
        const std::uint32_t n =
            strands_on_triangle(surface_triangle(field.depth, qx, qy, half), qx, qy, half, density);
        if (n > 0) rows[qy].push_back({qx, half, n});
      }
  });
  return rows;
}

// Strands on each row of pixel quads.
std::vector<std::uint64_t> strands_per_row(const RootedRows& rooted) {
  std::vector<std::uint64_t> rows(rooted.size(), 0);
  for (std::size_t qy = 0; qy < rooted.size(); ++qy)
    for (const RootedTriangle& t : rooted[qy]) rows[qy] += t.strands;
  return rows;
}

GrowthEstimate estimate_from_rows(const std::vector<std::uint64_t>& rows, const GrowSettings& s) {
  GrowthEstimate e;
  e.strands = std::accumulate(rows.begin(), rows.end(), std::uint64_t(0));
  e.bytes = e.strands * static_cast<std::uint64_t>(s.hair_segments + 3) * kBytesPerPoint;
  return e;
}

// Before the strand arrays are allocated: Embree's 32-bit point indices, and
// the memory (the whole render's is checked by add_fur before growing).
void check_fits(const DepthField& field, const GrowthEstimate& e, const GrowSettings& s) {
  const std::string what = "hair_density " + std::to_string(static_cast<long long>(s.hair_density)) +
                           " would grow " + std::to_string(e.strands) + " strands";
  const std::uint64_t points = e.strands * static_cast<std::uint64_t>(s.hair_segments + 3);
  if (points >= kMaxPoints)
    throw Error(what + ", more than 2^32 curve points; lower hair_density or hair_segments");
  // The strand arrays, and per pixel the depth field (5 floats, held
  // already), the recovery's working planes and a preview (about 9 more).
  const std::uint64_t pixels = static_cast<std::uint64_t>(field.depth.width) * field.depth.height;
  JobMemory need;
  need.strands = e.bytes;
  need.pixels = pixels * 14 * sizeof(float);
  need.held = pixels * 5 * sizeof(float);
  check_memory(need, what + "; they", "lower hair_density or hair_segments");
}

// The strand's path with its taper, then the phantom points beyond root and tip.
void store_strand(const ShapeContext& c, const std::vector<glm::vec3>& path, Strands& strands,
                  std::size_t strand) {
  const GrowSettings& s = c.settings;
  const int segments = s.hair_segments;
  for (int j = 0; j <= segments; ++j) {
    const float t = static_cast<float>(j) / segments;
    const float radius = 0.5f * c.width_pixels * (1.0f - (1.0f - s.tip_width) * t);
    const std::size_t i = strands.path_index(strand, j);
    strands.points[i] = glm::vec4(path[j], radius);
    strands.opacity[i] = s.fur_opacity * (1.0f - (1.0f - s.tip_opacity) * t);
  }
  strands.set_phantoms(strand);
}

void grow_row(const ShapeContext& c, std::uint32_t seed, int qy, const std::vector<RootedTriangle>& rooted,
              std::uint64_t first_strand, Strands& strands) {
  std::vector<glm::vec3> path(c.settings.hair_segments + 1);
  std::uint64_t strand = first_strand;
  for (const RootedTriangle& r : rooted) {
    const SurfaceTriangle t = surface_triangle(c.field.depth, r.qx, qy, r.half);
    for (std::uint32_t i = 0; i < r.strands; ++i, ++strand) {
      shape_strand(c, strand, place_root(t, r.qx, qy, r.half, i, seed), path);
      store_strand(c, path, strands, strand);
    }
  }
}

}  // namespace

GrowthEstimate estimate_growth(const DepthField& field, const FurMaps& maps, const GrowSettings& s) {
  check_map(maps.density, field.depth, "density", 1);
  const RootedRows rooted = rooted_triangles(field, quad_spans(field.mask), root_density(field, maps, s));
  return estimate_from_rows(strands_per_row(rooted), s);
}

Strands grow_fur(const DepthField& field, const FurMaps& maps, const GrowSettings& s,
                 const Progress& progress) {
  check_map(maps.density, field.depth, "density", 1);
  check_map(maps.length, field.depth, "length", 1);
  check_map(maps.direction, field.depth, "direction", 3);
  progress.report(kStage, 0.0);

  const RootDensity density = root_density(field, maps, s);
  const RootedRows rooted = rooted_triangles(field, quad_spans(field.mask), density);
  const std::vector<std::uint64_t> rows = strands_per_row(rooted);
  const GrowthEstimate estimate = estimate_from_rows(rows, s);
  check_fits(field, estimate, s);

  Strands strands;
  strands.segments = s.hair_segments;
  strands.points.resize(estimate.strands * strands.points_per_strand());
  strands.opacity.resize(strands.points.size());
  std::vector<std::uint64_t> first(rows.size(), 0);
  std::exclusive_scan(rows.begin(), rows.end(), first.begin(), std::uint64_t(0));

  const Scale scale = Scale::of_image(field.depth.width, field.depth.height);
  const glm::vec3 g(s.g_x, s.g_y, s.g_z);
  const float g_length = glm::length(g);
  const ShapeContext context{field, maps, s, scale.pixels(s.hair_length),
                             std::max(scale.pixels(s.clump_size), 1.0f),
                             g_length > 0.0f ? s.g_strength * g / g_length : glm::vec3(0.0f),
                             scale.pixels(s.hair_width)};

  // Rows in chunks, so progress and cancelling come between chunks.
  const int row_count = static_cast<int>(rows.size()), chunk = 64;
  for (int begin = 0; begin < row_count; begin += chunk) {
    const int end = std::min(row_count, begin + chunk);
    tbb::parallel_for(begin, end, [&](int qy) { grow_row(context, density.seed, qy, rooted[qy], first[qy], strands); });
    progress.report(kStage, static_cast<double>(end) / row_count);
  }
  return strands;
}

}  // namespace fur
