// --threads as a count, without LibTorch (the torch-free front checks it too).

#include <algorithm>
#include <thread>

#include <fmt/format.h>

#include "game/cli.h"
#include "util/errors.h"

namespace game::cli {

int resolve_threads(int requested) {
  if (requested < 0 || requested > kMaxThreads)
    throw InputError(fmt::format("--threads must be in [0, {}] (0 = all cores), got {}", kMaxThreads, requested));
  return requested > 0 ? requested : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace game::cli
