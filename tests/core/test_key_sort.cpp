// sort_keys: the compositor's sort of a pixel's fragment keys, a network of
// eight and branchless merges, must order any count of keys as std::sort does.

#include "common/key_sort.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

namespace fur {
namespace {

std::vector<std::uint64_t> sorted_by_std(std::vector<std::uint64_t> keys) {
  std::sort(keys.begin(), keys.end());
  return keys;
}

TEST(KeySort, OrdersEveryCountAsStdSortDoes) {
  std::mt19937_64 random(7);
  std::vector<std::uint64_t> scratch;
  // Counts around the network's runs of eight and the merges' powers of two.
  for (std::size_t count = 0; count <= 300; ++count)
    for (int trial = 0; trial < 4; ++trial) {
      std::vector<std::uint64_t> keys(count);
      // Trial 3 draws from few values, so that equal keys meet.
      for (auto& k : keys) k = trial == 3 ? random() % 5 : random();
      const std::vector<std::uint64_t> expected = sorted_by_std(keys);
      sort_keys(keys, scratch);
      ASSERT_EQ(keys, expected) << count << " keys, trial " << trial;
    }
}

TEST(KeySort, KeepsSortedAndReversedInputsRight) {
  std::vector<std::uint64_t> scratch, up(77), down(77);
  for (std::size_t i = 0; i < up.size(); ++i) up[i] = i, down[i] = up.size() - i;
  const std::vector<std::uint64_t> expected_up = up, expected_down = sorted_by_std(down);
  sort_keys(up, scratch);
  sort_keys(down, scratch);
  EXPECT_EQ(up, expected_up);
  EXPECT_EQ(down, expected_down);
}

}  // namespace
}  // namespace fur
