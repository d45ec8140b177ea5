#include "distributed/cluster.h"

#include <atomic>
#include <cstdlib>
#include <exception>
#include <mutex>

#include <fmt/format.h>

#include "distributed/mpi_session.h"
#include "util/parallel_jobs.h"

namespace game {

std::string Cluster::failure_prefix() const { return size() > 1 && !is_root() ? fmt::format("rank {}: ", rank()) : std::string(); }

namespace {
Cluster* live_world = nullptr;
}  // namespace

Cluster& world() {
  static LocalCluster local;
  return live_world ? *live_world : local;
}

void set_world(Cluster* live) { live_world = live; }

bool MpiSession::launched_by_mpi() {
  // Open MPI's mpirun, PMIx (srun --mpi=pmix, prterun) and PMI-1/2 (srun --mpi=pmi2) launchers.
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(name)) return true;
  return false;
}

void on_root(Cluster& ranks, const std::function<void()>& work) {
  std::string failure;
  std::exception_ptr local;
  if (ranks.is_root()) {
    try {
      work();
    } catch (const std::exception& e) {
      failure = e.what();
      local = std::current_exception();
    }
  }
  if (ranks.size() > 1) failure = ranks.broadcast(failure);
  if (!failure.empty()) ranks.note_shared_failure();
  if (local) std::rethrow_exception(local);
  if (!failure.empty()) throw StoppedByRoot(failure);
}

void fail_here_for_tests(const Cluster& ranks, const std::string& stage) {
  static const char* told = std::getenv("GAME_TEST_RANK_FAILS");
  static std::atomic<long> calls{0};
  if (!told || ranks.is_root()) return;
  const std::string spec = told;
  const auto colon = spec.find(':');
  if (colon == std::string::npos || spec.substr(0, colon) != stage) return;
  if (calls++ >= std::atol(spec.c_str() + colon + 1))
    throw std::runtime_error(fmt::format("failing as GAME_TEST_RANK_FAILS={} asks (a test of a failing rank)", spec));
}

void LocalCluster::run_jobs(const std::vector<std::size_t>& indices, int threads, const DistributedJob& job, const JobDone& done) {
  std::mutex done_mutex;
  run_parallel_jobs(indices.size(), threads, [&](std::size_t k) {
    const std::string result = job(indices[k]);
    std::lock_guard<std::mutex> lock(done_mutex);
    done(indices[k], result);
  });
}

}  // namespace game
