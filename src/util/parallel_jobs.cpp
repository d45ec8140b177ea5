#include "util/parallel_jobs.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace game {

std::size_t parallel_worker_count(std::size_t count, int threads) {
  return std::min<std::size_t>(static_cast<std::size_t>(std::max(1, threads)), std::max<std::size_t>(count, 1));
}

void run_parallel_jobs(std::size_t count, int threads, const std::function<void(std::size_t index, std::size_t worker)>& job) {
  std::atomic<std::size_t> next{0};
  std::mutex failure_mutex;
  std::exception_ptr failure;
  auto worker = [&](std::size_t worker_index) {
    while (true) {
      const std::size_t index = next++;
      if (index >= count) return;
      try {
        job(index, worker_index);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = count;
        return;
      }
    }
  };
  std::vector<std::thread> pool;
  const std::size_t n = parallel_worker_count(count, threads);
  for (std::size_t i = 0; i < n; ++i) pool.emplace_back(worker, i);
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

void run_parallel_jobs(std::size_t count, int threads, const std::function<void(std::size_t index)>& job) {
  run_parallel_jobs(count, threads, [&job](std::size_t index, std::size_t) { job(index); });
}

}  // namespace game
