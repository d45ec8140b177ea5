#pragma once
// A command's arguments written as one string in a test, split into words: at spaces, with
// '...' or "..." keeping a word with spaces (or a JSON value) together. No shell is involved:
// nothing else is special.

#include <string>
#include <vector>

namespace game::testing {

inline std::vector<std::string> words(const std::string& text) {
  std::vector<std::string> out;
  std::string word;
  bool in_word = false;
  char quote = 0;
  for (char c : text) {
    if (quote) {
      if (c == quote) {
        quote = 0;
      } else {
        word += c;
      }
    } else if (c == '\'' || c == '"') {
      quote = c;
      in_word = true;
    } else if (c == ' ' || c == '\n' || c == '\t') {
      if (in_word) out.push_back(word);
      word.clear();
      in_word = false;
    } else {
      word += c;
      in_word = true;
    }
  }
  if (in_word) out.push_back(word);
  return out;
}

}  // namespace game::testing
