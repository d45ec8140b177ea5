// game: learn explicit intertask mappings for transfer in reinforcement learning.
// Every failure prints one line "game: error: ..." on stderr and exits with status 2.

#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "game/cli.h"
#include "util/allocator.h"

int main(int argc, char** argv) {
  using namespace game::cli;
  game::keep_freed_memory();
  CLI::App app{"GAME: evolve intertask mappings for transfer in reinforcement learning (Mountain Car 2D -> 3D)", "game"};
  app.set_help_all_flag("--help-all", "Show the help of every subcommand");
  app.require_subcommand(1);
  app.fallthrough();  // global options may follow the subcommand

  GlobalOptions global;
  app.add_option("--threads", global.threads, "LibTorch intra-op threads, and parallel trials of an experiment (0 = all cores)")->capture_default_str();
  auto* seed = app.add_option("--seed", global.seed, "Base seed of everything stochastic in the command (overrides an experiment config's seed)")
                   ->capture_default_str();

  CommandTable table;
  register_env_commands(app, global, table);
  register_agent_commands(app, global, table);
  register_data_commands(app, global, table);
  register_models_commands(app, global, table);
  register_search_commands(app, global, table);
  register_experiment_commands(app, global, table);
  register_stats_commands(app, table);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::fprintf(stderr, "game: error: %s (see --help)\n", e.what());
    return 2;
  }
  global.seed_given = seed->count() > 0;
  try {
    configure_threads(global.threads);
    table.run_parsed();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "game: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
