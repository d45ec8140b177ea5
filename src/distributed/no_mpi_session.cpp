// MpiSession without MPI (GAME_WITH_MPI off): every command runs in one process, and one
// started as a rank of an MPI job is refused (K copies would each write the whole run).

#include <cstdio>
#include <cstdlib>

#include "distributed/mpi_session.h"

namespace game {

MpiSession::MpiSession(int*, char***) {
  if (launched_by_mpi()) {
    std::fprintf(stderr, "game: error: this game was built without MPI (GAME_WITH_MPI=OFF); run it without mpirun or srun, or rebuild with MPI\n");
    std::exit(2);
  }
}
MpiSession::~MpiSession() = default;

}  // namespace game
