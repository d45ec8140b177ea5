// Offline fitness speed, side by side in one run (one thread unless --threads N):
//   build/bench_fitness [--threads 1] [--reps 20]
// For MC3D (20 networks 4-20-1, tanh) at 20,000 and 100,000 source tuples and a Keepaway-sized
// task (19 target variables, 4 actions, 76 networks 19-20-1; 13 source variables, 3 actions;
// 100,000 tuples): milliseconds per uncached FE (each target action's m networks over the
// source tuples of the action it maps to); a "roofline" of one GEMM of that shape plus one
// tanh pass over the same number of elements; the one-sample-at-a-time loop (timed on
// 1,000 tuples, scaled to the full count); and the wall time of a whole GAME run of 240 FEs on
// MC3D at 20,000 tuples with the cache. The peer: the authors' Python code, about 470 ms per
// MC3D FE at 20,000 tuples and 113 s per 240-FE run (shared/ANCHORS.md).

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <ATen/Parallel.h>
#include <torch/torch.h>

#include "fitness/mapped_fitness.h"
#include "search/game_search.h"
#include "search/genetic_operators.h"
#include "util/allocator.h"

namespace {

using namespace game;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); }

TaskSpec synthetic_task(const std::string& name, int variables, int actions) {
  TaskSpec task{name, {}, {}};
  for (int j = 0; j < variables; ++j) task.state_variables.push_back({"v" + std::to_string(j), 0.0, 1.0});
  for (int a = 0; a < actions; ++a) task.actions.push_back("a" + std::to_string(a));
  return task;
}

TransitionBank random_bank(const TaskSpec& task, int hidden, Activation activation = Activation::Tanh) {
  const int outputs = task.num_actions() * task.num_state_variables();
  StackedMlp networks({task.num_state_variables(), {hidden}, activation}, outputs);
  for (int k = 0; k < outputs; ++k) networks.initialize(k, static_cast<std::uint64_t>(k));
  std::vector<int> rows(static_cast<std::size_t>(outputs));
  for (int k = 0; k < outputs; ++k) rows[static_cast<std::size_t>(k)] = k;
  return TransitionBank(task, {{networks, rows}});
}

TransitionDataset random_source(const TaskSpec& task, std::size_t n, std::uint64_t seed) {
  TransitionDataset data;
  data.task = task;
  Rng rng(seed);
  std::vector<double> s(static_cast<std::size_t>(task.num_state_variables())), s2(s.size());
  for (std::size_t i = 0; i < n; ++i) {
    for (auto& x : s) x = rng.uniform();
    for (auto& x : s2) x = rng.uniform();
    data.add(s, static_cast<int>(rng.below(static_cast<std::uint64_t>(task.num_actions()))), -1, s2, false);
  }
  return data;
}

void bench_case(const char* label, const TaskSpec& source, const TaskSpec& target, std::size_t tuples, int reps,
                Activation activation = Activation::Tanh) {
  const TransitionBank bank = random_bank(target, 20, activation);
  const TransitionDataset data = random_source(source, tuples, 1);
  MappedFitness fitness(bank, data);
  Rng rng(2);
  std::vector<IntertaskMapping> mappings;
  double rows = 0;  // tuples the networks see per FE: sum over target actions of their source action's tuples
  for (int r = 0; r < reps; ++r) {
    mappings.push_back(random_mapping(fitness.space(), rng));
    for (int b : mappings.back().action) rows += static_cast<double>(fitness.source_tuples(b)) / reps;
  }
  fitness.fitness_uncached(mappings[0]);  // warm up
  auto start = Clock::now();
  for (const auto& mapping : mappings) fitness.fitness_uncached(mapping);
  const double fe_ms = ms_since(start) / reps;

  // Roofline: one GEMM of the same shape ([rows, m] x [m, m * 20]) and one pass of the
  // activation (torch's own kernel) over its output.
  const int m = target.num_state_variables();
  const torch::Tensor x = torch::rand({static_cast<std::int64_t>(rows), m}), w = torch::rand({m, m * 20});
  torch::Tensor h = torch::matmul(x, w);
  start = Clock::now();
  for (int r = 0; r < reps; ++r) {
    h = torch::matmul(x, w);
    h = apply_activation(activation, h);
  }
  const double roofline_ms = ms_since(start) / reps;

  // One sample at a time, the way a per-tuple loop calls the networks.
  const std::size_t sampled = std::min<std::size_t>(1000, tuples);
  const IntertaskMapping mapping = random_mapping(fitness.space(), rng);
  start = Clock::now();
  double sink = 0;
  for (std::size_t i = 0; i < sampled; ++i) {
    std::vector<float> input(static_cast<std::size_t>(m));
    for (int j = 0; j < m; ++j) input[static_cast<std::size_t>(j)] = data.state(i, mapping.state[static_cast<std::size_t>(j)]);
    sink += bank.predict(torch::from_blob(input.data(), {1, m}, torch::kFloat32)).sum().item<float>();
  }
  const double loop_ms = ms_since(start) / static_cast<double>(sampled) * static_cast<double>(tuples);
  std::printf("%-34s %9.2f ms/FE   roofline %8.2f ms (FE/roofline %.2fx)   per-sample loop %10.0f ms (%.0fx slower)%s\n", label, fe_ms,
              roofline_ms, fe_ms / roofline_ms, loop_ms, loop_ms / fe_ms, sink == 12345.0 ? " " : "");
  if (std::string(label).rfind("MC3D, 20,000", 0) == 0)
    std::printf("%-34s %9.0fx faster per FE than the authors' Python (~470 ms)\n", "", 470.0 / fe_ms);
}

}  // namespace

int main(int argc, char** argv) {
  int threads = 1, reps = 20;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--threads") threads = std::atoi(argv[i + 1]);
    else if (flag == "--reps") reps = std::atoi(argv[i + 1]);
    else {
      std::fprintf(stderr, "bench_fitness: unknown option %s (--threads, --reps)\n", flag.c_str());
      return 2;
    }
  }
  keep_freed_memory();
  at::set_num_threads(threads);
  std::printf("offline fitness, %d thread(s), %d repetitions\n", threads, reps);
  const TaskSpec mc2d{"mc2d", {{"x", 0, 1}, {"x_dot", 0, 1}}, {"Left", "Neutral", "Right"}};
  const TaskSpec mc3d{"mc3d", {{"x", 0, 1}, {"x_dot", 0, 1}, {"y", 0, 1}, {"y_dot", 0, 1}}, {"Neutral", "West", "East", "South", "North"}};
  bench_case("MC3D, 20,000 tuples", mc2d, mc3d, 20000, reps);
  bench_case("MC3D, 20,000 tuples, ReLU networks", mc2d, mc3d, 20000, reps, Activation::Relu);
  bench_case("MC3D, 100,000 tuples", mc2d, mc3d, 100000, reps);
  bench_case("Keepaway-sized, 100,000 tuples", synthetic_task("keepaway-3v2", 13, 3), synthetic_task("keepaway-4v3", 19, 4), 100000,
             std::max(3, reps / 4));

  // A whole GAME run with the cache: 240 FEs, paper settings.
  const TransitionBank bank = random_bank(mc3d, 20);
  const TransitionDataset data = random_source(mc2d, 20000, 3);
  double total = 0;
  const int runs = 5;
  for (int r = 0; r < runs; ++r) {
    MappedFitness fitness(bank, data);
    const auto start = Clock::now();
    GameSearch(GameSettings::mountain_car()).run(fitness, 240, static_cast<std::uint64_t>(r));
    total += ms_since(start);
  }
  std::printf("GAME, 240 FEs, MC3D, 20,000 tuples, cached: %.1f ms per run (mean of %d; the authors' code: ~113 s)\n", total / runs, runs);
  return 0;
}
