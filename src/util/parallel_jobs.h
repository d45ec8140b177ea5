#pragma once
// The project's one thread pool for independent jobs (search trials, transfer trials, tuning
// runs, the models' cross-validation fits, the fitness's missing blocks): job i runs once, on
// whichever worker is free. The first exception stops the handing out of jobs and is rethrown
// once the running ones are done. Results do not depend on the thread count because every job
// writes only its own results from its own seed. (MPI's rank pool, distributed/mpi_cluster.cpp,
// is apart: its threads take their jobs from messages between ranks.)

#include <cstddef>
#include <functional>

namespace game {

// The workers run_parallel_jobs starts for `count` jobs on `threads` threads: at least one,
// never more than the jobs. A caller that keeps per-worker scratch sizes it with this.
std::size_t parallel_worker_count(std::size_t count, int threads);

// job(index, worker): worker, in [0, parallel_worker_count(count, threads)), is the same for
// every job that worker runs, so a job may use that worker's own scratch without a lock.
void run_parallel_jobs(std::size_t count, int threads, const std::function<void(std::size_t index, std::size_t worker)>& job);

// job(index), for jobs that need no per-worker state.
void run_parallel_jobs(std::size_t count, int threads, const std::function<void(std::size_t index)>& job);

}  // namespace game
