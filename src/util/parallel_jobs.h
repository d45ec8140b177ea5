#pragma once
// Independent jobs (search trials, transfer trials, tuning runs) on a few threads: job i
// runs once, on whichever thread is free. The first exception stops the handing out of jobs
// and is rethrown once the running ones are done. Results do not depend on the thread count
// because every job writes only its own results from its own seed.

#include <cstddef>
#include <functional>

namespace game {

void run_parallel_jobs(std::size_t count, int threads, const std::function<void(std::size_t)>& job);

}  // namespace game
