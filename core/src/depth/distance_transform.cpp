#include "depth/distance_transform.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <tbb/parallel_for.h>

#include "common/parallel.hpp"

namespace fur {
namespace {

constexpr float kFar = 1e20f;

// 1D squared distance transform of samples f (lower envelope of parabolas),
// with outside points at -1 and n beyond the ends. Writes n values of d.
void squared_distance_1d(const float* f, float* d, int n, std::vector<int>& v, std::vector<float>& z) {
  v.resize(n);
  z.resize(n + 1);
  const float inf = std::numeric_limits<float>::infinity();
  int k = 0;
  v[0] = 0;
  z[0] = -inf;
  z[1] = inf;
  for (int q = 1; q < n; ++q) {
    auto intersection = [&](int p) {
      return ((f[q] + float(q) * q) - (f[p] + float(p) * p)) / (2.0f * (q - p));
    };
    float s = intersection(v[k]);
    while (s <= z[k]) s = intersection(v[--k]);  // z[0] = -inf ends the loop
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = inf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    float dq = float(q - v[k]);
    float border = std::min(float(q + 1), float(n - q));
    d[q] = std::min(dq * dq + f[v[k]], border * border);
  }
}

}  // namespace

Image distance_to_silhouette(const Image& mask) {
  const int w = mask.width, h = mask.height;
  // Columns first: for a binary mask the column distance is the run length to
  // the nearest outside pixel, found by one scan down and one up. The scans go
  // row by row over strips of columns, so memory is read in order.
  Image squared(w, h, 1);
  for_each_column_strip(w, [&](int x0, int x1) {
    for (int y = 0; y < h; ++y)
      for (int x = x0; x < x1; ++x) {
        float above = y > 0 ? squared.at(x, y - 1) : 0.0f;  // here: the run length, not squared
        squared.at(x, y) = mask.at(x, y) >= 0.5f ? above + 1.0f : 0.0f;
      }
    std::vector<float> run_below(x1 - x0, 0.0f);
    for (int y = h - 1; y >= 0; --y)
      for (int x = x0; x < x1; ++x) {
        float& below = run_below[x - x0];
        below = std::min(squared.at(x, y), below + 1.0f);
        squared.at(x, y) = below * below;
      }
  });
  Image distance(w, h, 1);
  tbb::parallel_for(0, h, [&](int y) {
    std::vector<float> d(w), z;
    std::vector<int> v;
    squared_distance_1d(&squared.at(0, y), d.data(), w, v, z);
    for (int x = 0; x < w; ++x) {
      float m = std::clamp(mask.at(x, y), 0.0f, 1.0f);
      distance.at(x, y) = m >= 0.5f ? std::sqrt(d[x]) - 1.0f + m : m;
    }
  });
  return distance;
}

}  // namespace fur
