// run_cli(): every `game` subcommand, as the full binary (game-torch) and the tests run them.

#include "game/cli.h"

namespace game::cli {

int run_cli(int argc, const char* const* argv, std::string* error) {
  static const std::vector<CommandRegistrar> every_command{register_env_commands,    register_agent_commands,  register_data_commands,
                                                           register_models_commands, register_search_commands, register_experiment_commands,
                                                           register_stats_commands};
  return run_command_line(argc, argv, every_command, configure_threads, error);
}

int run_cli(const std::vector<std::string>& args, std::string* error) {
  std::vector<const char*> argv{"game"};
  for (const auto& a : args) argv.push_back(a.c_str());
  return run_cli(static_cast<int>(argv.size()), argv.data(), error);
}

}  // namespace game::cli
