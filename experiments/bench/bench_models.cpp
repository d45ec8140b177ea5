// The transition networks' grid search, trained by each engine in turn on the same data, grid,
// folds and seeds, in one run:
//   build/bench_models [--data FILE | --episodes 50] [--grid FILE] [--epochs N] [--threads 2]
//                      [--max-tuples 10000] [--engines kernel,torch]
// --data: a dataset from `game data collect` (default: MC3D, --episodes random episodes);
// --grid: a grid file (default: the authors' MC grid; --epochs N keeps one epoch count);
// --engines: any of kernel (the hand-written training step, the default), kernel:TARGET (the
// same with one instruction set: x86-64, avx2, avx512; how much float rounding alone moves the
// results), torch (LibTorch with autograd, the reference), separate (LibTorch, one network at
// a time); the first is the base the others are compared with.
// Prints each wall time, its ratio to the first engine's (goal for the MC3D grid on 2 cores:
// 60 s), how many networks chose the same setting, the largest test-MSE difference, and how
// far the cross-validation MSEs move, by learning rate.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <ATen/Parallel.h>

#include "data/collect.h"
#include "experiments/bench/bench_options.h"
#include "data/dataset_file.h"
#include "envs/registry.h"
#include "models/grid.h"
#include "models/simd_target.h"
#include "models/transition_trainer.h"
#include "util/allocator.h"

namespace {

const char* const kUsage =
    "usage: bench_models [--data FILE | --episodes 50] [--grid FILE] [--epochs N] [--threads 2]\n"
    "                    [--max-tuples 10000] [--engines kernel,torch]\n"
    "  The transition networks' grid search trained by each engine on the same data, grid, folds\n"
    "  and seeds. --data: a dataset from `game data collect` (default: MC3D, --episodes random\n"
    "  episodes); --grid: a grid file (default: the authors' MC grid; --epochs N keeps one epoch\n"
    "  count); --engines: kernel, kernel:x86-64|avx2|avx512, torch, separate (the first is the base).\n";

struct Run {
  std::string engine;
  double seconds = 0;
  game::TrainedBank bank;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void compare(const Run& base, const Run& other) {
  const auto& a = base.bank.networks;
  const auto& b = other.bank.networks;
  int same = 0;
  double largest = 0, largest_same = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const bool chosen_same = a[i].chosen.hidden == b[i].chosen.hidden && a[i].chosen.activation == b[i].chosen.activation &&
                             a[i].chosen.learning_rate == b[i].chosen.learning_rate && a[i].chosen.epochs == b[i].chosen.epochs;
    const double diff = std::abs(a[i].test_mse - b[i].test_mse);
    same += chosen_same ? 1 : 0;
    largest = std::max(largest, diff);
    if (chosen_same) largest_same = std::max(largest_same, diff);
  }
  std::printf("%s against %s: %.1fx faster; same setting chosen for %d of %zu networks; largest test-MSE difference %.3g (%.3g where the "
              "setting is the same)\n",
              base.engine.c_str(), other.engine.c_str(), other.seconds / base.seconds, same, a.size(), largest, largest_same);
  // Relative CV-MSE differences by learning rate: float rounding grows with the step size.
  const auto& ca = base.bank.report["cv_results"];
  const auto& cb = other.bank.report["cv_results"];
  std::map<double, std::vector<double>> relative;
  for (std::size_t i = 0; i < ca.size() && i < cb.size(); ++i) {
    const double x = ca[i]["cv_mse"].get<double>(), y = cb[i]["cv_mse"].get<double>();
    relative[ca[i]["learning_rate"].get<double>()].push_back(std::abs(x - y) / std::max(1e-300, std::abs(x)));
  }
  for (const auto& [lr, values] : relative)
    std::printf("  learning rate %-6g CV-MSE relative difference: median %.2g, largest %.2g (%zu settings)\n", lr, median(values),
                *std::max_element(values.begin(), values.end()), values.size());
}

}  // namespace

int main(int argc, char** argv) {
  int epochs = 0, episodes = 50, threads = 2;
  long max_tuples = 10000;
  std::string data_path, grid_path, engines = "kernel,torch";
  const char* program = "bench_models";
  auto count = [&](const char* flag, const std::string& v, long high) { return game::bench::count_option(program, flag, v, 1, high); };
  game::bench::parse_options(program, kUsage, argc, argv,
                       {{"--epochs", [&](const std::string& v) { epochs = static_cast<int>(count("--epochs", v, 100000)); }},
                        {"--episodes", [&](const std::string& v) { episodes = static_cast<int>(count("--episodes", v, 1000000)); }},
                        {"--threads", [&](const std::string& v) { threads = static_cast<int>(count("--threads", v, 256)); }},
                        {"--max-tuples", [&](const std::string& v) { max_tuples = count("--max-tuples", v, 100'000'000); }},
                        {"--data", [&](const std::string& v) { data_path = v; }},
                        {"--grid", [&](const std::string& v) { grid_path = v; }},
                        {"--engines", [&](const std::string& v) { engines = v; }}});
  // Every engine checked before any work, so a typo in the last one costs nothing.
  struct Engine {
    std::string kind, target;  // "kernel:avx2" -> kernel, avx2
  };
  std::vector<Engine> engine_list;
  std::stringstream list(engines);
  for (std::string engine; std::getline(list, engine, ',');) {
    const std::size_t colon = engine.find(':');
    const std::string kind = engine.substr(0, colon), target = colon == std::string::npos ? "" : engine.substr(colon + 1);
    if (kind != "kernel" && kind != "torch" && kind != "separate") {
      std::fprintf(stderr, "bench_models: --engines: unknown engine '%s' (kernel, kernel:TARGET, torch, separate)\n", engine.c_str());
      return 2;
    }
    const std::vector<std::string> runnable = game::kernel_targets();
    if (!target.empty() && (kind != "kernel" || std::find(runnable.begin(), runnable.end(), target) == runnable.end())) {
      std::fprintf(stderr, "bench_models: --engines: '%s': only the kernel takes a target, one this CPU runs\n", engine.c_str());
      return 2;
    }
    engine_list.push_back({kind, target});
  }
  try {
    game::keep_freed_memory();
    at::set_num_threads(threads);
    game::TransitionDataset data;
    if (data_path.empty()) {
      auto env = game::make_environment("mc3d");
      data = game::collect_random(*env, episodes, 1);
    } else {
      data = game::load_dataset(data_path);
    }
    game::TrainerOptions options;
    if (!grid_path.empty()) options.grid = game::load_grid(grid_path);
    if (epochs > 0) options.grid.epochs = {epochs};
    options.grid.max_tuples_per_action = max_tuples;
    options.seed = 1;
    std::printf("grid search on %s: %zu tuples (at most %ld per action), %zu settings x %d folds x %d networks, epochs up to %d, %d thread(s)\n",
                data.task.name.c_str(), data.size(), max_tuples, options.grid.settings(), options.folds,
                data.task.num_actions() * data.task.num_state_variables(), options.grid.epochs.back(), threads);

    std::vector<Run> runs;
    for (const auto& [kind, target] : engine_list) {
      options.batched = kind != "separate";
      options.engine = kind == "kernel" ? game::FitEngine::Kernel : game::FitEngine::Torch;
      const std::string best = game::kernel_target();
      if (!target.empty()) game::set_kernel_target(target);
      const auto start = std::chrono::steady_clock::now();
      game::TrainedBank bank = game::train_transition_bank(data, options);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const std::string label = kind == "kernel" ? "kernel (" + std::string(game::kernel_target()) + ")" : kind;
      game::set_kernel_target(best);
      std::printf("%-18s %8.2f s\n", label.c_str(), seconds);
      std::fflush(stdout);
      runs.push_back({label, seconds, std::move(bank)});
    }
    for (std::size_t r = 1; r < runs.size(); ++r) compare(runs[0], runs[r]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_models: %s\n", e.what());
    return 1;
  }
  return 0;
}
