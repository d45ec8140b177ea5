#pragma once
// MPI for the whole process, as main() holds it: under mpirun or srun (with GAME_WITH_MPI)
// the constructor initialises MPI and makes world() (cluster.h) the MPI job's ranks; the
// destructor finalises it. Started any other way, or built without MPI, it does nothing, so a
// plain `game` command never pays MPI's start-up.

namespace game {

class MpiSession {
 public:
  MpiSession(int* argc, char*** argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  // Whether this process was started as a rank of an MPI job (mpirun, srun).
  static bool launched_by_mpi();

 private:
  bool active_ = false;
};

}  // namespace game
