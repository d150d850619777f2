#pragma once
// Whether two Settings agree on what one stage reads: the preview's caches
// keep a stage's result while it does.

#include <cstddef>

#include "fur/settings.hpp"

namespace fur {
namespace detail {
// Whether every settings-table entry whose field lies in bytes
// [first_byte, first_byte + size) of a Settings holds the same value in `a`
// and `b`.
bool same_fields_in(const Settings& a, const Settings& b, std::size_t first_byte, std::size_t size);
}  // namespace detail

// True when every settings-table entry whose field lies inside `a.*group`
// (a.depth, a.light, ...) holds the same value in `b`. Floats compare by
// their bits, so that NaN ("auto") equals NaN; that is stricter than == only
// for signed zeros, which at worst recomputes a stage.
template <typename Group>
bool same_group(const Settings& a, const Settings& b, Group Settings::*group) {
  const auto* base = reinterpret_cast<const unsigned char*>(&a);
  const auto* member = reinterpret_cast<const unsigned char*>(&(a.*group));
  return detail::same_fields_in(a, b, static_cast<std::size_t>(member - base), sizeof(Group));
}

}  // namespace fur
