#include "game/cli.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <limits>
#include <regex>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "distributed/cluster.h"
#include "util/comma_list.h"
#include "util/errors.h"
#include "util/json_text.h"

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

// The forms a number on the command line takes: decimal digits, a '-' where negatives mean
// something, a decimal point and an exponent for reals. strtol/strtod (and CLI11, which reads
// every numeric option with them, base 0) also take "0x10" (16), "010" (8), " 7", "+7", "1e3"
// for an integer, "0x1p4", "nan" and "inf": each would be a typo read as another number.
bool is_decimal_integer(const std::string& text, bool negative_allowed) {
  static const std::regex signed_integer("-?[0-9]+"), unsigned_integer("[0-9]+");
  return std::regex_match(text, negative_allowed ? signed_integer : unsigned_integer);
}

// A finite decimal real: ERANGE on underflow still gives the nearest (denormal or zero) value,
// a number, so kept; overflow (1e999) is not finite.
bool is_finite_decimal(const std::string& text) {
  static const std::regex decimal(R"(-?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?)");
  if (!std::regex_match(text, decimal)) return false;
  errno = 0;
  const double value = std::strtod(text.c_str(), nullptr);
  return std::isfinite(value) && !(errno == ERANGE && std::fabs(value) > 1);
}

// Adds to every numeric option of `app` and its subcommands, before CLI11 converts the text
// and before the option's own checks (a transform runs first and may rewrite the text), the
// check that it has one of the forms above: "--threshold nan" or "--fes 0x10" is refused
// with the flag and the text ("--fes: '0x10' is not a decimal integer").
void require_decimal_numbers(CLI::App& app) {
  for (CLI::Option* option : app.get_options()) {
    const std::string type = option->get_type_name();
    const bool is_unsigned = type.rfind("UINT", 0) == 0, is_integer = is_unsigned || type.rfind("INT", 0) == 0;
    if (is_integer)
      option->transform(CLI::Validator(
          [is_unsigned](std::string& text) {
            if (!is_decimal_integer(text, !is_unsigned)) return fmt::format("'{}' is not a decimal integer", text);
            // Leading zeros go (CLI11 would read "010" as octal 8), keeping the sign and one digit.
            const std::size_t digits = text[0] == '-' ? 1 : 0, first = std::min(text.find_first_not_of('0', digits), text.size() - 1);
            text.erase(digits, first - digits);
            return std::string();
          },
          ""));
    else if (type.rfind("FLOAT", 0) == 0)
      option->transform(CLI::Validator(
          [](std::string& text) { return is_finite_decimal(text) ? std::string() : fmt::format("'{}' is not a finite decimal number", text); }, ""));
  }
  for (CLI::App* command : app.get_subcommands([](CLI::App*) { return true; })) require_decimal_numbers(*command);
}

}  // namespace

std::vector<double> parse_number_list(const std::string& text, const std::string& option) {
  std::vector<double> values;
  for (const auto& item : split_comma_list(text)) {
    if (!is_finite_decimal(item)) throw InputError(fmt::format("{}: '{}' is not a finite number", option, item));
    values.push_back(std::strtod(item.c_str(), nullptr));
  }
  if (values.empty()) throw InputError(fmt::format("{}: expected a comma-separated list of numbers", option));
  return values;
}

std::vector<int> parse_int_list(const std::string& text, const std::string& option) {
  std::vector<int> values;
  for (const auto& item : split_comma_list(text)) {
    errno = 0;
    const long value = is_decimal_integer(item, true) ? std::strtol(item.c_str(), nullptr, 10) : 0;
    if (!is_decimal_integer(item, true) || errno == ERANGE || value < INT32_MIN || value > INT32_MAX)
      throw InputError(fmt::format("{}: '{}' is not an integer", option, item));
    values.push_back(static_cast<int>(value));
  }
  if (values.empty()) throw InputError(fmt::format("{}: expected a comma-separated list of integers", option));
  return values;
}

std::uint64_t parse_unsigned(const std::string& text, const std::string& option) {
  // Decimal digits only: strtoull alone takes "-5" as 2^64 - 5, and " 7" or "0x10" too.
  const bool digits = is_decimal_integer(text, false);
  errno = 0;
  const unsigned long long value = digits ? std::strtoull(text.c_str(), nullptr, 10) : 0;
  if (!digits || errno == ERANGE)
    throw InputError(fmt::format("{} must be an integer in [0, {}], got '{}'", option, std::numeric_limits<std::uint64_t>::max(), text));
  return value;
}

namespace {

int fail(const std::string& message, std::string* error, const char* kind = "error", int status = 2) {
  Cluster& ranks = world();
  if (!ranks.prints_failure()) return status;  // the root reports it for every rank
  // Bad input fails every rank alike: the root reports it and ends the job, unless it is fine.
  if (!ranks.is_root()) std::this_thread::sleep_for(std::chrono::seconds(1));
  const std::string line = ranks.failure_prefix() + message;
  std::fprintf(stderr, "game: %s: %s\n", kind, line.c_str());
  std::fflush(stderr);
  if (error) *error = fmt::format("game: {}: {}", kind, line);
  ranks.end_job_after_failure(status);  // an MPI rank failing alone: the others may wait for it
  return status;
}

constexpr int kInternalErrorStatus = 70;  // EX_SOFTWARE

}  // namespace

int run_command_line(int argc, const char* const* argv, const std::vector<CommandRegistrar>& registrars, int (*set_threads)(int),
                     std::string* error) {
  CLI::App app{"GAME: evolve intertask mappings for transfer in reinforcement learning", "game"};
  app.set_help_all_flag("--help-all", "Show the help of every subcommand");
  app.require_subcommand(1);
  app.fallthrough();  // global options may follow the subcommand

  GlobalOptions global;
  app.add_option("--threads", global.threads, "LibTorch intra-op threads, and parallel trials of an experiment (0 = all cores)")
      ->capture_default_str();
  std::string seed_text = "0";  // parsed by parse_unsigned: CLI11 wraps a negative seed into a uint64
  auto* seed = app.add_option("--seed", seed_text, "Base seed of everything stochastic in the command (overrides an experiment config's seed)")
                   ->capture_default_str();

  CommandTable table;
  for (const CommandRegistrar add_commands : registrars) add_commands(app, global, table);
  require_decimal_numbers(app);

  // Results record their arguments and paths in JSON, which holds only UTF-8: a name that is
  // not would make the command fail after its work, when its results are written.
  for (int i = 1; i < argc; ++i)
    if (!is_valid_utf8(argv[i])) return fail(fmt::format("argument {} is not valid UTF-8 (results record their paths in JSON, which holds only UTF-8)", i), error);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    return fail(std::string(e.what()) + " (see --help)", error);
  }
  global.seed_given = seed->count() > 0;
  try {
    global.seed = parse_unsigned(seed_text, "--seed");
    set_threads(global.threads);
    table.run_parsed();
  } catch (const ProgrammingError& e) {
    return fail(std::string(e.what()) + " (a bug in game; please report it)", error, "internal error", kInternalErrorStatus);
  } catch (const std::exception& e) {
    return fail(e.what(), error);
  }
  return 0;
}

}  // namespace game::cli
