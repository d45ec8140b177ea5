#include "game/front.h"

#include <unistd.h>

#include <array>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>

#include "distributed/mpi_session.h"
#include "game/cli.h"

namespace game::cli {

namespace {

// The commands the front runs itself, each with what registers it.
struct TorchFreeCommand {
  std::string_view name;
  CommandRegistrar registrar;
};
constexpr std::array<TorchFreeCommand, 3> kTorchFreeCommands{
    {{"env", register_env_commands}, {"agent", register_agent_commands}, {"stats", register_stats_commands}}};
constexpr std::array<std::string_view, 2> kGlobalOptionsWithValue{"--threads", "--seed"};
constexpr const char* kFullBinaryName = "game-torch";

template <std::size_t N>
bool contains(const std::array<std::string_view, N>& names, std::string_view word) {
  for (const std::string_view name : names)
    if (name == word) return true;
  return false;
}

std::string own_folder() {
  std::array<char, PATH_MAX> path{};
  const ssize_t length = readlink("/proc/self/exe", path.data(), path.size() - 1);
  if (length <= 0) return ".";
  const std::string exe(path.data(), static_cast<std::size_t>(length));
  return exe.substr(0, exe.find_last_of('/'));
}

}  // namespace

bool is_torch_free_command(int argc, const char* const* argv) {
  if (MpiSession::launched_by_mpi()) return false;  // a rank of an MPI job needs the full binary's MPI session
  std::string_view command;
  for (int i = 1; i < argc; ++i) {
    const std::string_view word = argv[i];
    if (word == "--help-all") return false;  // lists every command's options
    if (!command.empty()) continue;
    if (contains(kGlobalOptionsWithValue, word)) {
      ++i;  // its value
    } else if (word.empty() || word[0] != '-') {
      command = word;
    } else if (word == "-h" || word == "--help") {
      return false;  // before a subcommand: the help that lists every command
    }
  }
  for (const TorchFreeCommand& c : kTorchFreeCommands)
    if (c.name == command) return true;
  return false;
}

int run_torch_free_cli(int argc, const char* const* argv) {
  static const std::vector<CommandRegistrar> torch_free_commands = [] {
    std::vector<CommandRegistrar> registrars;
    for (const TorchFreeCommand& c : kTorchFreeCommands) registrars.push_back(c.registrar);
    return registrars;
  }();
  return run_command_line(argc, argv, torch_free_commands, resolve_threads, nullptr);
}

int exec_full_binary(char** argv) {
  const std::string full = own_folder() + "/" + kFullBinaryName;
  execv(full.c_str(), argv);
  std::fprintf(stderr, "game: error: cannot run %s, the binary that holds the LibTorch commands: %s\n", full.c_str(), std::strerror(errno));
  return 2;
}

}  // namespace game::cli
