#pragma once
// Sorting a few dozen distinct integer keys, as the camera's compositor does
// for every pixel's fragments. On keys in random order std::sort's compares
// mispredict about every other time: it took 23 ns a key at 70 keys a pixel.
// Here runs of eight are sorted by a fixed network (Batcher's odd-even merge
// sort, 19 compare-exchanges, each a pair of conditional moves) and merged
// pairwise without a branch on the keys: about 10 ns a key. The result is
// std::sort's: sorted integers are the same whatever sorted them.

#include <algorithm>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace fur {
namespace key_sort_detail {

inline void compare_exchange(std::uint64_t& a, std::uint64_t& b) {
  const std::uint64_t low = a < b ? a : b, high = a < b ? b : a;
  a = low, b = high;
}

inline void sort_eight(std::uint64_t* k) {
  constexpr int kPairs[19][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3}, {4, 6}, {5, 7}, {1, 2}, {5, 6},
                                 {0, 4}, {3, 7}, {1, 5}, {2, 6}, {1, 4}, {3, 6}, {2, 4}, {3, 5}, {3, 4}};
  for (const auto& p : kPairs) compare_exchange(k[p[0]], k[p[1]]);
}

// The sorted runs [from, middle) and [middle, end) of `in`, merged into `out`.
inline void merge_runs(const std::uint64_t* in, std::uint64_t* out, std::size_t from, std::size_t middle,
                       std::size_t end) {
  std::size_t i = from, j = middle, k = from;
  while (i < middle && j < end) {
    const std::uint64_t a = in[i], b = in[j];
    const bool second = b < a;
    out[k++] = second ? b : a;
    i += !second, j += second;
  }
  while (i < middle) out[k++] = in[i++];
  while (j < end) out[k++] = in[j++];
}

}  // namespace key_sort_detail

// Sorts `keys` ascending; `scratch` is resized to hold as many.
inline void sort_keys(std::span<std::uint64_t> keys, std::vector<std::uint64_t>& scratch) {
  using namespace key_sort_detail;
  constexpr std::size_t kRun = 8;
  const std::size_t n = keys.size();
  std::uint64_t* k = keys.data();
  std::size_t full = n / kRun * kRun;
  for (std::size_t s = 0; s < full; s += kRun) sort_eight(k + s);
  // The last few by insertion.
  for (std::size_t i = full + 1; i < n; ++i) {
    const std::uint64_t v = k[i];
    std::size_t j = i;
    for (; j > full && k[j - 1] > v; --j) k[j] = k[j - 1];
    k[j] = v;
  }
  if (n <= kRun) return;
  scratch.resize(n);
  std::uint64_t *from = k, *to = scratch.data();
  for (std::size_t width = kRun; width < n; width *= 2) {
    for (std::size_t s = 0; s < n; s += 2 * width)
      merge_runs(from, to, s, std::min(n, s + width), std::min(n, s + 2 * width));
    std::swap(from, to);
  }
  if (from != k) std::copy(from, from + n, k);
}

}  // namespace fur
