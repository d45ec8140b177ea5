// The MPI job's ranks (GAME_WITH_MPI): MpiSession and the cluster it installs.
//
// run_jobs is a job pool in the root: each other rank says how many threads it works with
// (the root waits for every rank's hello and answers it, once per thread, before its own
// threads start), then every finished job's result goes to the root, which answers it with
// the next index or "stop". Every MPI call is made by the thread that
// called run_jobs (MPI_THREAD_FUNNELED); the other threads only run jobs. Waiting ranks
// poll with short sleeps instead of MPI's busy wait, so a rank that waits (for the root's
// models stage, say) leaves its core to the ranks that work.

#include <mpi.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstring>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>

#include <fmt/format.h>

#include "distributed/cluster.h"
#include "distributed/mpi_session.h"

namespace game {

namespace {

constexpr int kTagHello = 1;   // rank -> root: the number of threads (job slots) it works with
constexpr int kTagResult = 2;  // rank -> root: index, 1 (result follows) or 0 (error message follows)
constexpr int kTagAssign = 3;  // root -> rank: the next index for one slot, or kStop
constexpr std::uint64_t kStop = ~std::uint64_t{0};
constexpr auto kPoll = std::chrono::microseconds(200);

std::string encode_u64(std::uint64_t value) {
  std::string bytes(sizeof value, '\0');
  std::memcpy(bytes.data(), &value, sizeof value);
  return bytes;
}

std::uint64_t decode_u64(const std::string& bytes) {
  std::uint64_t value = 0;
  std::memcpy(&value, bytes.data(), sizeof value);
  return value;
}

void wait_for(MPI_Request& request) {
  int finished = 0;
  while (MPI_Test(&request, &finished, MPI_STATUS_IGNORE), !finished) std::this_thread::sleep_for(kPoll);
}

void send(const std::string& bytes, int to, int tag) { MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD); }

struct Message {
  int from = 0;
  int tag = 0;
  std::string bytes;
};

// A message from `source` with `tag` (MPI_ANY_* for any) if one has arrived.
bool poll(int source, int tag, Message& message) {
  int flag = 0;
  MPI_Status status;
  MPI_Iprobe(source, tag, MPI_COMM_WORLD, &flag, &status);
  if (!flag) return false;
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  message.bytes.assign(static_cast<std::size_t>(count), '\0');
  MPI_Recv(message.bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  message.from = status.MPI_SOURCE;
  message.tag = status.MPI_TAG;
  return true;
}

class MpiCluster final : public Cluster {
 public:
  MpiCluster() {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  int rank() const override { return rank_; }
  int size() const override { return size_; }

  void run_jobs(const std::vector<std::size_t>& indices, int threads, const DistributedJob& job, const JobDone& done) override {
    if (size_ == 1) return LocalCluster().run_jobs(indices, threads, job, done);
    std::string failure;
    std::exception_ptr local_failure;
    if (is_root())
      serve(indices, std::max(1, threads), job, done, failure, local_failure);
    else
      work(std::max(1, threads), job);
    failure = broadcast(failure);
    if (failure.empty()) return;
    note_shared_failure();
    if (local_failure) std::rethrow_exception(local_failure);
    if (is_root()) throw std::runtime_error(failure);
    throw StoppedByRoot(failure);
  }

  std::string broadcast(const std::string& from_root) override {
    std::uint64_t length = from_root.size();
    MPI_Request request;
    MPI_Ibcast(&length, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD, &request);
    wait_for(request);
    std::string text = is_root() ? from_root : std::string(length, '\0');
    if (length > 0) {
      MPI_Ibcast(text.data(), static_cast<int>(length), MPI_BYTE, 0, MPI_COMM_WORLD, &request);
      wait_for(request);
    }
    return text;
  }

  std::vector<std::string> all_gather(const std::string& mine) override {
    int length = static_cast<int>(mine.size());
    std::vector<int> lengths(static_cast<std::size_t>(size_));
    MPI_Request request;
    MPI_Iallgather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, MPI_COMM_WORLD, &request);
    wait_for(request);
    std::vector<int> offsets(static_cast<std::size_t>(size_));
    int total = 0;
    for (int r = 0; r < size_; ++r) offsets[static_cast<std::size_t>(r)] = total, total += lengths[static_cast<std::size_t>(r)];
    std::string all(static_cast<std::size_t>(total), '\0');
    MPI_Iallgatherv(mine.data(), length, MPI_BYTE, all.data(), lengths.data(), offsets.data(), MPI_BYTE, MPI_COMM_WORLD, &request);
    wait_for(request);
    std::vector<std::string> texts;
    for (int r = 0; r < size_; ++r)
      texts.push_back(
          all.substr(static_cast<std::size_t>(offsets[static_cast<std::size_t>(r)]), static_cast<std::size_t>(lengths[static_cast<std::size_t>(r)])));
    return texts;
  }

  void end_job_after_failure(int status) override {
    if (size_ > 1 && !failure_shared_) MPI_Abort(MPI_COMM_WORLD, status);
  }

 private:
  // The root: its own `threads` run jobs beside the other ranks' while this thread answers them.
  void serve(const std::vector<std::size_t>& indices, int threads, const DistributedJob& job, const JobDone& done, std::string& failure,
             std::exception_ptr& local_failure) {
    std::mutex mutex;  // cursor and failure
    std::mutex done_mutex;
    std::size_t cursor = 0;
    auto next = [&]() -> std::uint64_t {
      std::lock_guard<std::mutex> lock(mutex);
      if (!failure.empty() || cursor >= indices.size()) return kStop;
      return indices[cursor++];
    };
    auto fail = [&](const std::string& message, std::exception_ptr exception) {
      std::lock_guard<std::mutex> lock(mutex);
      if (failure.empty()) failure = message, local_failure = exception;
    };
    auto finish = [&](std::size_t index, const std::string& result) {
      std::lock_guard<std::mutex> lock(done_mutex);
      done(index, result);
    };
    int hellos = 0;
    long open_slots = 0;
    auto assign = [&](int to) {
      const std::uint64_t index = next();
      send(encode_u64(index), to, kTagAssign);
      if (index == kStop) --open_slots;
    };
    auto hello = [&](const Message& message) {
      ++hellos;
      const auto slots = static_cast<long>(decode_u64(message.bytes));
      open_slots += slots;
      for (long s = 0; s < slots; ++s) assign(message.from);
    };
    // Every rank's first jobs before the root's own, so that a rank that comes late (it was
    // still loading the run folder's files) still gets its share.
    Message message;
    while (hellos < size_ - 1)
      if (poll(MPI_ANY_SOURCE, kTagHello, message))
        hello(message);
      else
        std::this_thread::sleep_for(kPoll);
    std::atomic<int> running{threads};
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
      pool.emplace_back([&] {
        for (std::uint64_t index; (index = next()) != kStop;) {
          try {
            finish(index, job(index));
          } catch (const std::exception& e) {
            fail(e.what(), std::current_exception());
          }
        }
        --running;
      });
    while (open_slots > 0 || running > 0) {
      if (!poll(MPI_ANY_SOURCE, MPI_ANY_TAG, message)) {
        std::this_thread::sleep_for(kPoll);
        continue;
      }
      if (message.tag == kTagResult) {
        const std::uint64_t index = decode_u64(message.bytes);
        const bool ok = message.bytes[sizeof index] == 1;
        std::string body = message.bytes.substr(sizeof index + 1);
        if (ok) {
          try {
            finish(index, body);
          } catch (const std::exception& e) {
            fail(e.what(), std::current_exception());
          }
        } else {
          fail(fmt::format("rank {}: {}", message.from, body), nullptr);
        }
        assign(message.from);
      }
    }
    for (auto& t : pool) t.join();
  }

  // Any other rank: `threads` run what the root hands out; this thread carries the messages.
  void work(int threads, const DistributedJob& job) {
    std::mutex mutex;
    std::condition_variable wake;
    std::deque<std::uint64_t> inbox;
    std::deque<std::string> outbox;
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
      pool.emplace_back([&] {
        while (true) {
          std::uint64_t index;
          {
            std::unique_lock<std::mutex> lock(mutex);
            wake.wait(lock, [&] { return !inbox.empty(); });
            index = inbox.front();
            inbox.pop_front();
          }
          if (index == kStop) return;
          std::string message = encode_u64(index);
          try {
            std::string result = job(index);
            message += '\1';
            message += result;
          } catch (const std::exception& e) {
            message += '\0';
            message += e.what();
          }
          std::lock_guard<std::mutex> lock(mutex);
          outbox.push_back(std::move(message));
        }
      });
    send(encode_u64(static_cast<std::uint64_t>(threads)), 0, kTagHello);
    int stops = 0;
    Message message;
    while (stops < threads) {
      std::deque<std::string> ready;
      {
        std::lock_guard<std::mutex> lock(mutex);
        ready.swap(outbox);
      }
      for (const std::string& result : ready) send(result, 0, kTagResult);
      if (poll(0, kTagAssign, message)) {
        const std::uint64_t index = decode_u64(message.bytes);
        if (index == kStop) ++stops;
        {
          std::lock_guard<std::mutex> lock(mutex);
          inbox.push_back(index);
        }
        wake.notify_one();
      } else if (ready.empty()) {
        std::this_thread::sleep_for(kPoll);
      }
    }
    for (auto& t : pool) t.join();
  }

  int rank_ = 0;
  int size_ = 1;
};

}  // namespace

MpiSession::MpiSession(int* argc, char*** argv) {
  if (!launched_by_mpi()) return;
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  static MpiCluster cluster;
  set_world(&cluster);
  active_ = true;
}

MpiSession::~MpiSession() {
  if (!active_) return;
  set_world(nullptr);
  MPI_Finalize();
}

}  // namespace game
