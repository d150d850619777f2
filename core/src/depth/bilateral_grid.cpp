#include "depth/bilateral_grid.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <tbb/parallel_for.h>

#include "common/parallel.hpp"
#include "depth/luminance.hpp"

namespace fur {
namespace {

// Grid cells per sigma. Trilinear splatting and slicing each blur by a tent of
// variance 1/6 cell^2; with two cells per sigma the rest of the blur is a
// Gaussian of sqrt(4 - 1/3) cells, close enough to the exact filter (the test
// compares against a brute-force bilateral filter).
constexpr float kCellsPerSigma = 2.0f;
// A grid larger than this (16M cells, 128 MiB) gets coarser range cells.
constexpr std::size_t kMaxCells = std::size_t(1) << 24;

// The cells are laid from the frame's corner, whatever part of the frame the
// values cover: cell (i, j) of the grid is cell (first_i + i, first_j + j) of
// the frame's, and a crop holding every pixel of weight above 0 is filtered
// exactly as the whole frame (the cells beyond it are empty, and adding an
// empty cell's zeros changes no sum).
struct GridShape {
  int nx = 0, ny = 0, nr = 0;
  int origin_x = 0, origin_y = 0;  // where the values' pixel (0, 0) is in the frame
  int first_i = 0, first_j = 0;    // the frame's cell index of the grid's first cell
  float spatial_cell = 1.0f;   // pixels per cell
  float range_cell = 1.0f;     // value units per cell
  float range_origin = 0.0f;
  std::size_t cells() const { return std::size_t(nx) * ny * nr; }
  std::size_t at(int j, int i, int r) const { return (std::size_t(j) * nx + i) * nr + r; }
  // Frame grid coordinates of the centre of the values' pixel column x / row y.
  float grid_x(int x) const { return (x + origin_x + 0.5f) / spatial_cell; }
  float grid_y(int y) const { return (y + origin_y + 0.5f) / spatial_cell; }
};

GridShape plan_grid(int width, int height, int origin_x, int origin_y, ValueRange range,
                    float spatial_sigma, float range_sigma) {
  GridShape g;
  g.origin_x = origin_x, g.origin_y = origin_y;
  g.spatial_cell = std::max(spatial_sigma / kCellsPerSigma, 1.0f);
  g.range_cell = range_sigma / kCellsPerSigma;
  g.range_origin = range.min;
  // Every pixel's lower cell and the one after it.
  g.first_i = static_cast<int>(g.grid_x(0));
  g.first_j = static_cast<int>(g.grid_y(0));
  g.nx = static_cast<int>(g.grid_x(width - 1)) - g.first_i + 2;
  g.ny = static_cast<int>(g.grid_y(height - 1)) - g.first_j + 2;
  auto range_cells = [&] { return static_cast<int>((range.max - range.min) / g.range_cell) + 2; };
  g.nr = range_cells();
  while (g.cells() > kMaxCells) {
    g.range_cell *= 1.5f;
    g.nr = range_cells();
  }
  return g;
}

// Blur the remaining width of a Gaussian after the two tents (see kCellsPerSigma).
std::vector<float> blur_kernel(float sigma_in_cells) {
  float sigma = std::sqrt(std::max(sigma_in_cells * sigma_in_cells - 1.0f / 3.0f, 0.0f));
  int radius = static_cast<int>(std::ceil(3.0f * sigma));
  std::vector<float> k(2 * radius + 1);
  float sum = 0.0f;
  for (int i = -radius; i <= radius; ++i)
    sum += k[i + radius] = sigma > 0.0f ? std::exp(-0.5f * i * i / (sigma * sigma)) : 1.0f;
  for (float& w : k) w /= sum;
  return k;
}

// Homogeneous grid: per cell the weighted sum of values and the sum of weights.
struct Cell {
  float value = 0.0f;
  float weight = 0.0f;
};

// Each grid row j gathers the image rows that touch it, so every cell is
// written by one task and the sums do not depend on the thread count.
std::vector<Cell> splat(const Image& values, const Image& weights, const GridShape& g) {
  std::vector<Cell> grid(g.cells());
  tbb::parallel_for(0, g.ny, [&](int local_j) {
    const int j = g.first_j + local_j;  // in the frame, as the rows' coordinates
    int y_begin = std::max(0, static_cast<int>(std::floor((j - 1) * g.spatial_cell - 0.5f)) - g.origin_y);
    int y_end = std::min(values.height, static_cast<int>(std::ceil((j + 1) * g.spatial_cell)) - g.origin_y);
    for (int y = y_begin; y < y_end; ++y) {
      float gy = g.grid_y(y);
      int j0 = static_cast<int>(gy);
      float wy = j0 == j ? 1.0f - (gy - j0) : (j0 + 1 == j ? gy - j0 : 0.0f);
      if (wy <= 0.0f) continue;
      for (int x = 0; x < values.width; ++x) {
        float w = weights.at(x, y) * wy;
        if (w <= 0.0f) continue;
        float v = values.at(x, y);
        float gx = g.grid_x(x), gr = (v - g.range_origin) / g.range_cell;
        int i0 = static_cast<int>(gx), r0 = std::clamp(static_cast<int>(gr), 0, g.nr - 2);
        float fx = gx - i0, fr = std::clamp(gr - r0, 0.0f, 1.0f);
        for (int di = 0; di < 2; ++di)
          for (int dr = 0; dr < 2; ++dr) {
            float c = w * (di ? fx : 1 - fx) * (dr ? fr : 1 - fr);
            Cell& cell = grid[g.at(local_j, i0 - g.first_i + di, r0 + dr)];
            cell.value += c * v;
            cell.weight += c;
          }
      }
    }
  });
  return grid;
}

// One separable pass along an axis with the given stride; outside the grid is empty.
void blur_axis(std::vector<Cell>& grid, const GridShape& g, int axis, const std::vector<float>& k) {
  const int n = axis == 0 ? g.nr : (axis == 1 ? g.nx : g.ny);
  const std::size_t stride = axis == 0 ? 1 : (axis == 1 ? std::size_t(g.nr) : std::size_t(g.nx) * g.nr);
  const std::size_t lines = g.cells() / n;
  const int radius = static_cast<int>(k.size() / 2);
  std::vector<Cell> out(grid.size());
  tbb::parallel_for(std::size_t(0), lines, [&](std::size_t line) {
    // The line's first cell: split `line` into the indices of the other two axes.
    std::size_t inner = stride, start = (line / inner) * inner * n + line % inner;
    for (int i = 0; i < n; ++i) {
      Cell sum;
      for (int t = std::max(-radius, -i); t <= std::min(radius, n - 1 - i); ++t) {
        const Cell& c = grid[start + (i + t) * stride];
        sum.value += k[t + radius] * c.value;
        sum.weight += k[t + radius] * c.weight;
      }
      out[start + i * stride] = sum;
    }
  });
  grid.swap(out);
}

Image slice(const Image& values, const std::vector<Cell>& grid, const GridShape& g) {
  Image out(values.width, values.height, 1);
  for_each_row(values.height, [&](int y) {
    float gy = g.grid_y(y);
    int j0 = static_cast<int>(gy);
    float fy = gy - j0;
    for (int x = 0; x < values.width; ++x) {
      float v = values.at(x, y);
      float gx = g.grid_x(x), gr = (v - g.range_origin) / g.range_cell;
      int i0 = static_cast<int>(gx), r0 = std::clamp(static_cast<int>(gr), 0, g.nr - 2);
      float fx = gx - i0, fr = std::clamp(gr - r0, 0.0f, 1.0f);
      Cell sum;
      for (int dj = 0; dj < 2; ++dj)
        for (int di = 0; di < 2; ++di)
          for (int dr = 0; dr < 2; ++dr) {
            float c = (dj ? fy : 1 - fy) * (di ? fx : 1 - fx) * (dr ? fr : 1 - fr);
            const Cell& cell = grid[g.at(j0 - g.first_j + dj, i0 - g.first_i + di, r0 + dr)];
            sum.value += c * cell.value;
            sum.weight += c * cell.weight;
          }
      out.at(x, y) = sum.weight > 1e-12f ? sum.value / sum.weight : v;
    }
  });
  return out;
}

}  // namespace

Image bilateral_grid_filter(const Image& values, const Image& weights, float spatial_sigma,
                            float range_sigma, int origin_x, int origin_y) {
  const ValueRange range = masked_range(values, weights);
  if (!(range.max > range.min) || !(range_sigma > 0.0f)) return values;
  const GridShape g =
      plan_grid(values.width, values.height, origin_x, origin_y, range, spatial_sigma, range_sigma);
  std::vector<Cell> grid = splat(values, weights, g);
  blur_axis(grid, g, 0, blur_kernel(range_sigma / g.range_cell));
  blur_axis(grid, g, 1, blur_kernel(spatial_sigma / g.spatial_cell));
  blur_axis(grid, g, 2, blur_kernel(spatial_sigma / g.spatial_cell));
  return slice(values, grid, g);
}

}  // namespace fur
