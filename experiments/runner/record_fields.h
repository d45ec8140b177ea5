#pragma once
// Fields of a record read back from a run folder (search, trial and tuning files): what the
// writer wrote, or a problem. Each returns "" when the field holds what its writer writes, else
// what is wrong, naming the field ("'steps' must be a list of integers in [1, 1e+09], got ...").
// The callers decide what a problem means: a search file is refused naming it; a trial or
// tuning file is run again.

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

namespace game::record {

// A JSON integer in [min, max] (or null where `nullable`).
std::string integer(const nlohmann::json& record, const char* key, long double min, long double max, bool nullable = false);
// A finite number in [min, max] (or null where `nullable`).
std::string number(const nlohmann::json& record, const char* key, double min, double max, bool nullable = false);
// A list of such integers / numbers, of at least `min_length` elements (and at most
// `max_length`: with both equal, exactly that many).
std::string integers(const nlohmann::json& record, const char* key, long double min, long double max, std::size_t min_length = 0,
                     std::size_t max_length = SIZE_MAX);
std::string numbers(const nlohmann::json& record, const char* key, double min, double max, std::size_t min_length = 0);

// The first problem of several checks, or "".
template <typename... Problems>
std::string first(const Problems&... problems) {
  std::string found;
  ((found = found.empty() ? problems : found), ...);
  return found;
}

}  // namespace game::record
