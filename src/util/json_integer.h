#pragma once
// Integers from JSON a user wrote, strictly: only a JSON integer that fits the declared type
// (not true, not 2.5, not 5e56, not 2^40 for an int, not -1 for an unsigned count). nlohmann's
// get<int>() would truncate a large integer silently and convert an out-of-range float with
// undefined behaviour (found by tests/fuzz/fuzz_config).

#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "util/errors.h"
#include "util/json_text.h"

namespace game {

// Whether `v` is a JSON integer in [min, max] (long double holds every 64-bit integer exactly).
inline bool json_integer_within(const nlohmann::json& v, long double min, long double max) {
  if (!v.is_number_integer()) return false;
  const long double x = v.is_number_unsigned() ? static_cast<long double>(v.get<std::uint64_t>()) : static_cast<long double>(v.get<std::int64_t>());
  return x >= min && x <= max;
}

// `v` as a T; throws InputError "WHAT must be an integer in [min, max], got V".
template <typename T>
T json_integer(const nlohmann::json& v, const std::string& what, T min = std::numeric_limits<T>::lowest(), T max = std::numeric_limits<T>::max()) {
  static_assert(std::is_integral_v<T> && !std::is_same_v<T, bool>);
  if (!json_integer_within(v, static_cast<long double>(min), static_cast<long double>(max)))
    throw InputError(fmt::format("{} must be an integer in [{}, {}], got {}", what, min, max, brief_json(v)));
  return v.get<T>();
}

// A JSON array of such integers.
template <typename T>
std::vector<T> json_integers(const nlohmann::json& v, const std::string& what, T min = std::numeric_limits<T>::lowest(),
                             T max = std::numeric_limits<T>::max()) {
  if (!v.is_array()) throw InputError(fmt::format("{} must be a list of integers, got {}", what, brief_json(v)));
  std::vector<T> out;
  for (const auto& item : v) out.push_back(json_integer<T>(item, what, min, max));
  return out;
}

}  // namespace game
