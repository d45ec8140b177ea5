#pragma once
// The one parser of comma-separated lists ("x,x_dot|Neutral,Left", "--actions Right,Left",
// "--a 1,2,3"): items in order, empty ones kept ("a,,b" and a trailing comma give an empty
// item, for the caller to refuse by name), nothing for an empty text.

#include <sstream>
#include <string>
#include <vector>

namespace game {

inline std::vector<std::string> split_comma_list(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) items.push_back(item);
  if (!text.empty() && text.back() == ',') items.emplace_back();
  return items;
}

}  // namespace game
