// same_group: which stage's settings differ, as the preview's caches ask.

#include "preview/settings_equal.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <type_traits>
#include <variant>

#include "fur/settings_table.hpp"

namespace fur {
namespace {

// Which of the stage groups differ between a and b, as letters.
std::string differing_groups(const Settings& a, const Settings& b) {
  std::string groups;
  if (!same_group(a, b, &Settings::input)) groups += 'i';
  if (!same_group(a, b, &Settings::depth)) groups += 'd';
  if (!same_group(a, b, &Settings::light)) groups += 'l';
  if (!same_group(a, b, &Settings::grow)) groups += 'g';
  if (!same_group(a, b, &Settings::shade)) groups += 's';
  if (!same_group(a, b, &Settings::surface)) groups += 'u';
  if (!same_group(a, b, &Settings::render)) groups += 'r';
  if (!same_group(a, b, &Settings::glass)) groups += 'x';
  return groups;
}

TEST(SettingsEqual, EqualSettingsAreTheSameInEveryGroup) {
  EXPECT_EQ(differing_groups(Settings{}, Settings{}), "");
}

TEST(SettingsEqual, AutoEqualsAuto) {
  Settings a, b;
  ASSERT_TRUE(std::isnan(a.depth.l_hmax) && std::isnan(a.light.intensity));
  b.depth.l_hmax = std::numeric_limits<float>::quiet_NaN();
  EXPECT_TRUE(same_group(a, b, &Settings::depth));
  b.depth.l_hmax = 0.5f;
  EXPECT_FALSE(same_group(a, b, &Settings::depth));
}

TEST(SettingsEqual, EveryKeyBelongsToItsOwnGroupOnly) {
  const Settings base;
  for (const SettingInfo& info : settings_table()) {
    Settings changed = base;
    std::visit(
        [](auto* value) {
          using Field = std::remove_pointer_t<decltype(value)>;
          if constexpr (std::is_same_v<Field, bool>) *value = !*value;
          else if constexpr (std::is_same_v<Field, std::string>) *value += "x";
          else if constexpr (std::is_same_v<Field, float>) *value = std::isnan(*value) ? 0.5f : *value + 1.0f;
          else if constexpr (std::is_enum_v<Field>) *value = static_cast<Field>(static_cast<int>(*value) + 1);
          else *value += 1;
        },
        info.field_of(changed));
    EXPECT_EQ(differing_groups(base, changed).size(), 1u) << info.key;
  }
  Settings depth = base, grow = base;
  depth.depth.shape_prior = 0.1f;
  grow.grow.hair_length = 0.05f;
  EXPECT_EQ(differing_groups(base, depth), "d");
  EXPECT_EQ(differing_groups(base, grow), "g");
}

}  // namespace
}  // namespace fur
