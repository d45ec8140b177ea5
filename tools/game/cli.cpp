#include "game/cli.h"

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <limits>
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

std::vector<double> parse_number_list(const std::string& text, const std::string& option) {
  std::vector<double> values;
  for (const auto& item : split_comma_list(text)) {
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(item.c_str(), &end);
    // ERANGE on underflow still gives the nearest (denormal or zero) value: a number, so kept.
    if (item.empty() || *end != '\0' || (errno == ERANGE && std::fabs(value) > 1) || !std::isfinite(value))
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

std::uint64_t parse_unsigned(const std::string& text, const std::string& option) {
  // Decimal digits only: strtoull alone takes "-5" as 2^64 - 5, and " 7" or "0x10" too.
  const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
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
