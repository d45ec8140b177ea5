// game: learn explicit intertask mappings for transfer in reinforcement learning.
// Every failure prints one line "game: error: ..." on stderr and exits with status 2.
// This is the front (front.h): torch-free commands run here, the rest in game-torch.

#include "game/front.h"
#include "util/allocator.h"
#include "util/interrupt_cleanup.h"

int main(int argc, char** argv) {
  if (!game::cli::is_torch_free_command(argc, argv)) return game::cli::exec_full_binary(argv);
  game::keep_freed_memory();
  game::install_interrupt_cleanup();
  return game::cli::run_torch_free_cli(argc, argv);
}
