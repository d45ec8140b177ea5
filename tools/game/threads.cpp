#include <algorithm>
#include <thread>

#include <ATen/Parallel.h>

#include "game/cli.h"

namespace game::cli {

int configure_threads(int requested) {
  const int threads = resolve_threads(requested);
  // LibTorch's intra-op pool at most one thread a core: more only contend, and making 1024 of
  // them took LibTorch a minute of CPU before any work (the count is still the trials' threads).
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  at::set_num_threads(std::min(threads, cores));
  return threads;
}

}  // namespace game::cli
