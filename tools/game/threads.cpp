#include <ATen/Parallel.h>

#include "game/cli.h"

namespace game::cli {

int configure_threads(int requested) {
  const int threads = resolve_threads(requested);
  at::set_num_threads(threads);
  return threads;
}

}  // namespace game::cli
