// game-torch: every `game` command, LibTorch linked. The `game` front (front.h) runs the
// torch-free commands itself and hands every other one to this binary.
// Every failure prints one line "game: error: ..." on stderr and exits with status 2.

#include "distributed/mpi_session.h"
#include "game/cli.h"
#include "util/allocator.h"
#include "util/interrupt_cleanup.h"

int main(int argc, char** argv) {
  game::keep_freed_memory();
  game::install_interrupt_cleanup();  // Ctrl-C: no temporaries or lock left behind, exit 130
  const game::MpiSession mpi(&argc, &argv);  // a rank of mpirun / srun: world() is the MPI job
  return game::cli::run_cli(argc, argv);
}
