#pragma once
// The ranks a command runs on: one process (always, without GAME_WITH_MPI), or every rank of
// an MPI job started by mpirun or srun. The interface names no MPI type, so it is cheap to
// include; mpi_cluster.cpp holds the only MPI code.
//
// Every call below but rank()/size() is collective: every rank makes it, in the same order.
// The root (rank 0) owns the files; the other ranks compute and send their results to it.
// world() is process-wide state, like LibTorch's thread count: an MPI job has one world, set
// up by MpiSession (mpi_session.h) in main() before anything else runs.

#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace game {

// On the ranks other than the root, when the run stops for a failure the root reports.
struct StoppedByRoot : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A job's result is text (JSON, a dumped tensor, ...) so that it can travel between ranks.
using DistributedJob = std::function<std::string(std::size_t index)>;
using JobDone = std::function<void(std::size_t index, const std::string& result)>;

class Cluster {
 public:
  virtual ~Cluster() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  bool is_root() const { return rank() == 0; }

  // job(i) once for every i in `indices` (the root's list; the other ranks' is ignored), on
  // whichever rank has a free thread (`threads` at a time in each rank, the root included);
  // done(i, result) runs on the root, one call at a time, as each result comes in. A job that
  // throws stops the handing out; the jobs running finish and reach done(); then every rank
  // throws: the root the job's exception (from another rank: std::runtime_error "rank R:
  // what()"), the other ranks StoppedByRoot.
  virtual void run_jobs(const std::vector<std::size_t>& indices, int threads, const DistributedJob& job, const JobDone& done) = 0;
  // The root's text, on every rank.
  virtual std::string broadcast(const std::string& from_root) = 0;
  // Every rank's text, in rank order, on every rank.
  virtual std::vector<std::string> all_gather(const std::string& mine) = 0;

  // For the command line's error path. Whether this rank prints an error that ends the
  // command: every rank prints its own, but a failure the root already reports for all.
  bool prints_failure() const { return is_root() || !failure_shared_; }
  // "rank R: " on a rank other than the root, so that the user sees where it failed.
  std::string failure_prefix() const;
  // After this rank printed an error the other ranks do not know of, ends the MPI job (the
  // other ranks may be waiting for this one); otherwise does nothing.
  virtual void end_job_after_failure(int status) {}
  // A collective call agreed on a failure: every rank knows of it.
  void note_shared_failure() { failure_shared_ = true; }

 protected:
  bool failure_shared_ = false;
};

// The process's ranks: a one-process cluster unless an MpiSession is live.
Cluster& world();
// For MpiSession only: the live cluster (nullptr: back to one process).
void set_world(Cluster* live);

// Runs work() on the root only; the other ranks wait. A failure there stops every rank as
// run_jobs does (the root rethrows it, the others throw StoppedByRoot with its message).
void on_root(Cluster& ranks, const std::function<void()>& work);

// For the tests of a failing rank: with GAME_TEST_RANK_FAILS=STAGE:N in the environment, a
// rank other than the root throws in its call N + 1 of fail_here_for_tests(STAGE).
void fail_here_for_tests(const Cluster& ranks, const std::string& stage);

// One process: run_jobs is run_parallel_jobs over the indices.
class LocalCluster final : public Cluster {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  void run_jobs(const std::vector<std::size_t>& indices, int threads, const DistributedJob& job, const JobDone& done) override;
  std::string broadcast(const std::string& from_root) override { return from_root; }
  std::vector<std::string> all_gather(const std::string& mine) override { return {mine}; }
};

}  // namespace game
