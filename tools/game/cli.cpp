#include "game/cli.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "util/comma_list.h"
#include "util/errors.h"

namespace game::cli {

bool CommandTable::run_parsed() const {
  for (const auto& [command, run] : commands_) {
    if (command->parsed()) {
      run();
      return true;
    }
  }
  return false;
}

namespace {

}  // namespace

std::vector<double> parse_number_list(const std::string& text, const std::string& option) {
  std::vector<double> values;
  for (const auto& item : split_comma_list(text)) {
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(value))
      throw InputError(fmt::format("{}: '{}' is not a finite number", option, item));
    values.push_back(value);
  }
  if (values.empty()) throw InputError(fmt::format("{}: expected a comma-separated list of numbers", option));
  return values;
}

std::vector<int> parse_int_list(const std::string& text, const std::string& option) {
  std::vector<int> values;
  for (const auto& item : split_comma_list(text)) {
    char* end = nullptr;
    errno = 0;
    const long value = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || errno == ERANGE || value < INT32_MIN || value > INT32_MAX)
      throw InputError(fmt::format("{}: '{}' is not an integer", option, item));
    values.push_back(static_cast<int>(value));
  }
  if (values.empty()) throw InputError(fmt::format("{}: expected a comma-separated list of integers", option));
  return values;
}

}  // namespace game::cli
