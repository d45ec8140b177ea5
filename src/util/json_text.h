#pragma once
// JSON read from a file or a string someone else made (configs, grids, meta.json, search and
// trial files): strictly, so that a hostile or careless file is one clear error, never a crash
// or a silently different meaning. Nesting deeper than kMaxJsonDepth is refused (a config
// nested 100,000 deep used to overflow the stack further on), and so is a key that appears twice
// in one object (nlohmann::json keeps the last one: the earlier value would be ignored unseen).

#include <cstddef>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace game {

inline constexpr int kMaxJsonDepth = 256;

// Parses `text`; throws InputError "ORIGIN: not valid JSON (...)" naming what is wrong.
nlohmann::json parse_json(const std::string& text, const std::string& origin);

// read_file(path) then parse_json, the path as origin.
nlohmann::json read_json_file(const std::string& path);

// Whether `text` is valid UTF-8 (what JSON holds: nlohmann::json refuses to write anything else).
bool is_valid_utf8(std::string_view text);

// `value` as compact JSON for a message, cut to about `limit` characters ("..." and the size
// after): a 100 MB value must not become a 100 MB error line.
std::string brief_json(const nlohmann::json& value, std::size_t limit = 120);

}  // namespace game
