#pragma once
// Shared pieces of the `game` command line: global options, the table of subcommands, and
// parsers for the comma-separated lists that options take.

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace CLI {
class App;
}

namespace game::cli {

struct GlobalOptions {
  int threads = 0;          // 0 = all cores
  std::uint64_t seed = 0;   // base seed of everything stochastic in the command
  bool seed_given = false;  // --seed was on the command line (it then overrides a config's seed)
};

// Each leaf subcommand registers what it runs; main() runs the one that was parsed.
class CommandTable {
 public:
  void add(CLI::App* command, std::function<void()> run) { commands_.emplace_back(command, std::move(run)); }
  // Runs the parsed command; returns false if none was.
  bool run_parsed() const;

 private:
  std::vector<std::pair<CLI::App*, std::function<void()>>> commands_;
};

// A group of subcommands: adds them (with what they run) to the application.
using CommandRegistrar = void (*)(CLI::App& app, const GlobalOptions& global, CommandTable& table);

void register_env_commands(CLI::App& app, const GlobalOptions& global, CommandTable& table);
void register_agent_commands(CLI::App& app, const GlobalOptions& global, CommandTable& table);
void register_data_commands(CLI::App& app, const GlobalOptions& global, CommandTable& table);
void register_models_commands(CLI::App& app, const GlobalOptions& global, CommandTable& table);
void register_search_commands(CLI::App& app, const GlobalOptions& global, CommandTable& table);
void register_experiment_commands(CLI::App& app, const GlobalOptions& global, CommandTable& table);
void register_stats_commands(CLI::App& app, const GlobalOptions& global, CommandTable& table);

// "1,2.5,-3" -> numbers; throws InputError naming `option` and the bad item.
std::vector<double> parse_number_list(const std::string& text, const std::string& option);
std::vector<int> parse_int_list(const std::string& text, const std::string& option);
// A decimal integer in [0, 2^64 - 1], nothing else (no sign, space or hex); throws InputError
// naming `option` and the text.
std::uint64_t parse_unsigned(const std::string& text, const std::string& option);

// Parses argv with the subcommands of `registrars`, sets the threads with `set_threads` (it
// returns the count in force) and runs the parsed command: the part of run_cli() that does not
// depend on which commands a binary holds.
int run_command_line(int argc, const char* const* argv, const std::vector<CommandRegistrar>& registrars, int (*set_threads)(int),
                     std::string* error);

// The whole `game` command line: parses argv (argv[0] is the program name), runs the parsed
// command and returns the exit status: 0, or 2 after printing one line "game: error: ..." on
// stderr (also stored in *error when given, without the newline). --help prints and returns 0.
// main() is this call; tests drive argument and error cases through it in-process.
int run_cli(int argc, const char* const* argv, std::string* error = nullptr);
// The same with the arguments after the program name.
int run_cli(const std::vector<std::string>& args, std::string* error = nullptr);

// More threads than any machine this runs on has cores: a typo (100000 hung in thread start-up).
constexpr int kMaxThreads = 1024;
// --threads as a count: 0 = all cores; refuses a negative count or one past kMaxThreads.
int resolve_threads(int requested);
// Sets LibTorch's intra-op threads to resolve_threads(requested); returns the count in force.
int configure_threads(int requested);

}  // namespace game::cli
