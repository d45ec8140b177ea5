#include "util/json_text.h"

#include <cstdint>
#include <set>
#include <vector>

#include <fmt/format.h>

#include "util/atomic_file.h"
#include "util/errors.h"

namespace game {

namespace {

// Thrown from the parser's callback, which nlohmann::json lets through.
struct Refused {
  std::string why;
};

}  // namespace

nlohmann::json parse_json(const std::string& text, const std::string& origin) {
  // One set of keys per object being read; arrays hold a slot too, so the stack follows depth.
  std::vector<std::set<std::string>> keys;
  const nlohmann::json::parser_callback_t strict = [&](int depth, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    switch (event) {
      case Event::object_start:
      case Event::array_start:
        if (depth >= kMaxJsonDepth) throw Refused{fmt::format("nested more than {} deep", kMaxJsonDepth)};
        keys.emplace_back();
        break;
      case Event::object_end:
      case Event::array_end:
        if (!keys.empty()) keys.pop_back();
        break;
      case Event::key:
        if (!keys.empty() && !keys.back().insert(parsed.get<std::string>()).second)
          throw Refused{fmt::format("the key '{}' appears twice in one object", parsed.get<std::string>())};
        break;
      case Event::value:
        break;
    }
    return true;
  };
  try {
    return nlohmann::json::parse(text, strict);
  } catch (const Refused& e) {
    throw InputError(fmt::format("{}: not valid JSON ({})", origin, e.why));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: not valid JSON ({})", origin, e.what()));
  }
}

nlohmann::json read_json_file(const std::string& path) { return parse_json(read_file(path), path); }

bool is_valid_utf8(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    // The sequence's length, and the smallest code point it may encode (overlong forms refused).
    const int length = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    if (length == 0 || i + static_cast<std::size_t>(length) > text.size()) return false;
    std::uint32_t code = length == 1 ? c : c & (0x7F >> length);
    for (int k = 1; k < length; ++k) {
      const auto next = static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]);
      if ((next >> 6) != 0x2) return false;
      code = (code << 6) | (next & 0x3F);
    }
    static constexpr std::uint32_t kSmallest[] = {0, 0, 0x80, 0x800, 0x10000};
    if (code < kSmallest[length] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return false;
    i += static_cast<std::size_t>(length);
  }
  return true;
}

std::string brief_json(const nlohmann::json& value, std::size_t limit) {
  std::string text = value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (text.size() <= limit) return text;
  const std::size_t total = text.size();
  text.resize(limit);
  return fmt::format("{}... ({} characters)", text, total);
}

}  // namespace game
