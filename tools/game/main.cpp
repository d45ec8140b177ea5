// game: learn explicit intertask mappings for transfer in reinforcement learning.
// Every failure prints one line "game: error: ..." on stderr and exits with status 2.

#include "game/cli.h"
#include "util/allocator.h"

int main(int argc, char** argv) {
  game::keep_freed_memory();
  return game::cli::run_cli(argc, argv);
}
