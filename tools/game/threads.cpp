#include <thread>

#include <ATen/Parallel.h>
#include <fmt/format.h>

#include "game/cli.h"
#include "util/errors.h"

namespace game::cli {

int configure_threads(int requested) {
  if (requested < 0 || requested > kMaxThreads)
    throw InputError(fmt::format("--threads must be in [0, {}] (0 = all cores), got {}", kMaxThreads, requested));
  const int threads = requested > 0 ? requested : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  at::set_num_threads(threads);
  return threads;
}

}  // namespace game::cli
