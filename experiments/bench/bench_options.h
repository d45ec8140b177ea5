#pragma once
// The hand-written benches' command lines: `--flag VALUE` pairs. --help prints the usage and
// exits 0; an unknown flag, a flag without its value or a malformed number is one line on
// stderr and exit 2 (a typo must not run the defaults for minutes).

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <string>

namespace game::bench {

using OptionHandlers = std::map<std::string, std::function<void(const std::string& value)>>;

[[noreturn]] inline void refuse_option(const char* program, const std::string& why) {
  std::fprintf(stderr, "%s: %s (--help lists the options)\n", program, why.c_str());
  std::exit(2);
}

inline void parse_options(const char* program, const char* usage, int argc, char** argv, const OptionHandlers& handlers) {
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--help" || flag == "-h") {
      std::fputs(usage, stdout);
      std::exit(0);
    }
    const auto handler = handlers.find(flag);
    if (handler == handlers.end()) refuse_option(program, "unknown option " + flag);
    if (i + 1 >= argc) refuse_option(program, flag + " needs a value");
    handler->second(argv[++i]);
  }
}

// A decimal count in [low, high] for `flag`, or the refusal.
inline long count_option(const char* program, const std::string& flag, const std::string& text, long low, long high) {
  errno = 0;
  char* end = nullptr;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || text[0] == ' ' || *end != '\0' || errno != 0 || value < low || value > high)
    refuse_option(program, flag + " " + text + ": expected a whole number from " + std::to_string(low) + " to " + std::to_string(high));
  return value;
}

}  // namespace game::bench
