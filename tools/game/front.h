#pragma once
// The `game` front: the commands that never touch a tensor (env, agent, stats) run in a binary
// that does not link LibTorch, so they start in milliseconds instead of paying the ~0.4 s that
// loading Debian's LibTorch (about 290 shared libraries) and initialising it costs. Every other
// command, --help and any run under an MPI launcher is handed to the full binary, game-torch,
// beside the front, by exec: the same process, arguments and environment, so its output, exit
// status and MPI rank are the full binary's own.

namespace game::cli {

// Whether argv names one of the torch-free commands as its subcommand (the first word that is
// neither an option nor a global option's value), without --help-all.
bool is_torch_free_command(int argc, const char* const* argv);

// The torch-free commands' command line (run_cli with only env, agent and stats).
int run_torch_free_cli(int argc, const char* const* argv);

// Replaces this process by game-torch from the front's own folder with the same argv; returns
// only if that fails, after printing one line "game: error: ..." (status 2).
int exec_full_binary(char** argv);

}  // namespace game::cli
