#pragma once
// A stable counting sort of indices by a small integer key: what the
// renderer uses to group strands by image square, shadow lookups by light
// and fragments by pixel, each in the order they came within a group (so
// that the result is the same on any thread count).

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fur {

// `order`: the indices 0..count-1 by key(i) in [0, keys), ties in index
// order; `starts`: keys + 1 entries, where each key's indices begin in
// `order` (starts[keys] == count).
template <typename Key>
void counting_order(std::size_t count, std::size_t keys, Key&& key, std::vector<std::uint32_t>& starts,
                    std::vector<std::uint32_t>& order) {
  starts.assign(keys + 1, 0);
  for (std::size_t i = 0; i < count; ++i) ++starts[key(i) + 1];
  for (std::size_t k = 0; k < keys; ++k) starts[k + 1] += starts[k];
  order.resize(count);
  for (std::size_t i = 0; i < count; ++i) order[starts[key(i)]++] = static_cast<std::uint32_t>(i);
  // Each start was advanced to the next key's: moved back one key.
  for (std::size_t k = keys; k > 0; --k) starts[k] = starts[k - 1];
  starts[0] = 0;
}

}  // namespace fur
