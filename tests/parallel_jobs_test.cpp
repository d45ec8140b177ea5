// The project's one thread pool (util/parallel_jobs.h): every job once, the worker index a
// job may key per-worker scratch on, and the first exception.

#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "util/parallel_jobs.h"

namespace game {
namespace {

TEST(ParallelJobs, WorkerCountIsAtLeastOneAndAtMostTheJobs) {
  EXPECT_EQ(parallel_worker_count(10, 4), 4u);
  EXPECT_EQ(parallel_worker_count(2, 8), 2u);
  EXPECT_EQ(parallel_worker_count(0, 3), 1u);
  EXPECT_EQ(parallel_worker_count(5, 0), 1u);
  EXPECT_EQ(parallel_worker_count(5, -2), 1u);
}

TEST(ParallelJobs, EveryJobRunsOnceWhateverTheThreads) {
  for (int threads : {1, 2, 3, 8}) {
    std::vector<std::atomic<int>> runs(37);
    run_parallel_jobs(runs.size(), threads, [&](std::size_t i) { ++runs[i]; });
    for (std::size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(runs[i].load(), 1) << "job " << i << ", " << threads << " threads";
  }
}

// What per-worker scratch relies on: a worker index is in range and belongs to one thread,
// so two jobs running at once never share it.
TEST(ParallelJobs, EachWorkerIndexBelongsToOneThread) {
  const std::size_t count = 64;
  const int threads = 4;
  std::mutex mutex;
  std::map<std::size_t, std::thread::id> thread_of_worker;
  std::map<std::thread::id, std::size_t> worker_of_thread;
  std::vector<std::atomic<int>> busy(parallel_worker_count(count, threads));
  bool shared = false;
  run_parallel_jobs(count, threads, [&](std::size_t, std::size_t worker) {
    ASSERT_LT(worker, busy.size());
    if (++busy[worker] != 1) shared = true;                     // another job holds this worker's scratch now
    std::this_thread::sleep_for(std::chrono::milliseconds(1));  // lets the workers overlap
    {
      std::lock_guard<std::mutex> lock(mutex);
      const auto id = std::this_thread::get_id();
      EXPECT_TRUE(thread_of_worker.emplace(worker, id).first->second == id) << "worker " << worker << " on two threads";
      EXPECT_EQ(worker_of_thread.emplace(id, worker).first->second, worker) << "a thread with two worker indices";
    }
    --busy[worker];
  });
  EXPECT_FALSE(shared);
}

TEST(ParallelJobs, TheFirstExceptionStopsTheHandingOutAndIsRethrown) {
  std::atomic<int> ran{0};
  EXPECT_THROW(run_parallel_jobs(100, 1,
                                 [&](std::size_t i) {
                                   ++ran;
                                   if (i == 3) throw std::runtime_error("job 3");
                                 }),
               std::runtime_error);
  EXPECT_EQ(ran.load(), 4);  // one worker: jobs 0-3, none after the failure
  try {
    run_parallel_jobs(50, 4, [&](std::size_t i, std::size_t) {
      if (i == 10) throw std::invalid_argument("job 10");
    });
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "job 10");
  }
}

}  // namespace
}  // namespace game
