#include "preview/settings_equal.hpp"

#include <bit>
#include <cstdint>
#include <string>
#include <type_traits>
#include <variant>

#include "fur/settings_table.hpp"

namespace fur {
namespace {

template <typename T>
bool same_value(const T& a, const T& b) {
  if constexpr (std::is_same_v<T, float>) return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b);
  else return a == b;
}

// Where `field` lies in `settings`, in bytes from its start.
std::size_t offset_in(const Settings& settings, const SettingField& field) {
  const auto* base = reinterpret_cast<const unsigned char*>(&settings);
  return std::visit(
      [&](auto* value) { return static_cast<std::size_t>(reinterpret_cast<const unsigned char*>(value) - base); },
      field);
}

}  // namespace

namespace detail {

bool same_fields_in(const Settings& a, const Settings& b, std::size_t first_byte, std::size_t size) {
  // The table's accessors take a mutable Settings; reading through them is safe.
  Settings& mutable_a = const_cast<Settings&>(a);
  Settings& mutable_b = const_cast<Settings&>(b);
  for (const SettingInfo& info : settings_table()) {
    const SettingField field_a = info.field_of(mutable_a);
    const std::size_t offset = offset_in(a, field_a);
    if (offset < first_byte || offset >= first_byte + size) continue;
    const SettingField field_b = info.field_of(mutable_b);
    const bool same = std::visit(
        [&](auto* value_a) {
          using Field = std::remove_pointer_t<decltype(value_a)>;
          return same_value(*value_a, *std::get<Field*>(field_b));
        },
        field_a);
    if (!same) return false;
  }
  return true;
}

}  // namespace detail
}  // namespace fur
