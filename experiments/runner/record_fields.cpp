#include "experiments/runner/record_fields.h"

#include <cmath>

#include <fmt/format.h>

#include "util/json_integer.h"
#include "util/json_text.h"

namespace game::record {

namespace {

const nlohmann::json* field(const nlohmann::json& record, const char* key) {
  if (!record.is_object() || !record.contains(key)) return nullptr;
  return &record.at(key);
}

bool number_within(const nlohmann::json& v, double min, double max) {
  return v.is_number() && std::isfinite(v.get<double>()) && v.get<double>() >= min && v.get<double>() <= max;
}

std::string missing(const char* key) { return fmt::format("has no '{}'", key); }

}  // namespace

std::string integer(const nlohmann::json& record, const char* key, long double min, long double max, bool nullable) {
  const nlohmann::json* v = field(record, key);
  if (!v) return missing(key);
  if ((nullable && v->is_null()) || json_integer_within(*v, min, max)) return "";
  return fmt::format("'{}' must be an integer in [{:.10g}, {:.10g}]{}, got {}", key, static_cast<double>(min), static_cast<double>(max),
                     nullable ? " or null" : "", brief_json(*v));
}

std::string number(const nlohmann::json& record, const char* key, double min, double max, bool nullable) {
  const nlohmann::json* v = field(record, key);
  if (!v) return missing(key);
  if ((nullable && v->is_null()) || number_within(*v, min, max)) return "";
  return fmt::format("'{}' must be a number in [{:.10g}, {:.10g}]{}, got {}", key, min, max, nullable ? " or null" : "", brief_json(*v));
}

std::string integers(const nlohmann::json& record, const char* key, long double min, long double max, std::size_t min_length,
                     std::size_t max_length) {
  const nlohmann::json* v = field(record, key);
  if (!v) return missing(key);
  bool ok = v->is_array() && v->size() >= min_length && v->size() <= max_length;
  for (std::size_t k = 0; ok && k < v->size(); ++k) ok = json_integer_within((*v)[k], min, max);
  if (ok) return "";
  const std::string count = min_length == max_length ? std::to_string(min_length) : fmt::format("at least {}", min_length);
  return fmt::format("'{}' must be a list of {} integers in [{:.10g}, {:.10g}], got {}", key, count, static_cast<double>(min),
                     static_cast<double>(max), brief_json(*v));
}

std::string numbers(const nlohmann::json& record, const char* key, double min, double max, std::size_t min_length) {
  const nlohmann::json* v = field(record, key);
  if (!v) return missing(key);
  bool ok = v->is_array() && v->size() >= min_length;
  for (std::size_t k = 0; ok && k < v->size(); ++k) ok = number_within((*v)[k], min, max);
  if (ok) return "";
  return fmt::format("'{}' must be a list of at least {} numbers in [{:.10g}, {:.10g}], got {}", key, min_length, min, max, brief_json(*v));
}

}  // namespace game::record
