// The transition networks' grid search on MC3D data, batched against one network at a time,
// with the same grid, folds, data and epochs, in one run:
//   build/bench_models [--epochs 2] [--episodes 50] [--threads 1] [--max-tuples 10000]
// Prints both wall times, the ratio (goal: at least 10x) and the largest difference between
// the two banks' test MSEs (they train the same networks from the same seeds).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <ATen/Parallel.h>

#include "data/collect.h"
#include "envs/registry.h"
#include "models/transition_trainer.h"
#include "util/allocator.h"

int main(int argc, char** argv) {
  int epochs = 2, episodes = 50, threads = 1;
  long max_tuples = 10000;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    const int value = std::atoi(argv[i + 1]);
    if (flag == "--epochs")
      epochs = value;
    else if (flag == "--episodes")
      episodes = value;
    else if (flag == "--threads")
      threads = value;
    else if (flag == "--max-tuples")
      max_tuples = value;
    else {
      std::fprintf(stderr, "bench_models: unknown option %s (--epochs, --episodes, --threads, --max-tuples)\n", flag.c_str());
      return 2;
    }
  }
  game::keep_freed_memory();
  at::set_num_threads(threads);
  auto env = game::make_environment("mc3d");
  const game::TransitionDataset data = game::collect_random(*env, episodes, 1);
  game::TrainerOptions options;
  options.grid.epochs = {epochs};
  options.grid.max_tuples_per_action = max_tuples;
  options.seed = 1;
  std::printf("MC3D grid search: %zu tuples (at most %ld per action), %zu settings x 5 folds x 20 networks, %d epoch(s), %d thread(s)\n", data.size(),
              max_tuples, options.grid.settings(), epochs, threads);

  auto timed = [&](bool batched) {
    options.batched = batched;
    const auto start = std::chrono::steady_clock::now();
    game::TrainedBank bank = game::train_transition_bank(data, options);
    return std::make_pair(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), bank);
  };
  const auto [batched_seconds, batched] = timed(true);
  std::printf("batched:              %8.2f s\n", batched_seconds);
  std::fflush(stdout);
  const auto [separate_seconds, separate] = timed(false);
  std::printf("one network at a time: %8.2f s\n", separate_seconds);
  double largest = 0;
  for (std::size_t i = 0; i < batched.networks.size(); ++i)
    largest = std::max(largest, std::abs(batched.networks[i].test_mse - separate.networks[i].test_mse));
  std::printf("ratio (one at a time / batched): %.1fx   largest test-MSE difference: %.2g\n", separate_seconds / batched_seconds, largest);
  return 0;
}
