#pragma once
// Reading a config's keys strictly (experiment configs, searcher settings): each key once, in
// its declared type and range. An integer key takes only a JSON integer that fits its type
// (not true, not 2.5, not 2^40 for an int, not -1 for an unsigned seed); a real takes a finite
// number; a key the config does not know is refused with the keys it does. Every message names the origin, the key and the value.

#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "util/errors.h"
#include "util/json_text.h"
#include "util/json_integer.h"

namespace game {

class ConfigReader {
 public:
  // `prefix` names a nested object's keys in messages ("tuning." gives 'tuning.alpha').
  ConfigReader(const nlohmann::json& config, std::string origin, std::string prefix = "");

  // Reads `key` into `out` when present, keeping `out` (the default) when absent.
  template <typename T>
  void read(const std::string& key, T& out, T min = std::numeric_limits<T>::lowest(), T max = std::numeric_limits<T>::max());
  void read(const std::string& key, bool& out);
  void read(const std::string& key, std::string& out, const std::set<std::string>& allowed);
  // A list of finite numbers, each in [min, max].
  void read(const std::string& key, std::vector<double>& out, double min, double max);
  // The raw value of `key` (null when absent), marked as known.
  const nlohmann::json& raw(const std::string& key);

  // Refuses any key not read. Call once all keys are read.
  void refuse_unknown() const;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  const std::string& origin() const { return origin_; }

 private:
  const nlohmann::json& config_;
  std::string origin_;
  std::string prefix_;
  std::set<std::string> known_;
};

template <typename T>
void ConfigReader::read(const std::string& key, T& out, T min, T max) {
  static_assert(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>);
  const nlohmann::json& v = raw(key);
  if (v.is_null()) return;
  if constexpr (std::is_integral_v<T>) {
    if (!json_integer_within(v, static_cast<long double>(min), static_cast<long double>(max)))
      fail(key, fmt::format("must be an integer in [{}, {}], got {}", min, max, brief_json(v)));
    out = v.get<T>();
  } else {
    if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < min || v.get<double>() > max)
      fail(key, fmt::format("must be a number in [{}, {}], got {}", min, max, brief_json(v)));
    out = v.get<T>();
  }
}

}  // namespace game
