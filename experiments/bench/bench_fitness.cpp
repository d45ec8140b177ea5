// Offline fitness speed against this machine's own limit, side by side in one run (one thread
// unless --threads N):
//   build/bench_fitness [--threads 1] [--reps 20] [--kernel x86-64|avx2|avx512] [--keepaway-search TUPLES]
//   build/bench_fitness --activation-ulps 40 [--kernel ...]: the tanh's and logistic's worst
//   errors over every float in [-40, 40] (about a minute), nothing else.
// Cases: MC3D (20 networks 4-20-1, tanh, and ReLU) at 20,000 and 100,000 source tuples, and a
// Keepaway-sized task (19 target variables, 4 actions, 76 networks 19-20-1; 13 source
// variables, 3 actions; 100,000 tuples), and the same task with the networks the authors' grid
// picked on the Keepaway main job (42 of 76 are 60-60) on its D_source's 32,000 tuples. Per case:
//   - the uncached FE (fitness_uncached: the v blocks the mapping needs, network_kernel.h) and,
//     in the same run, the LibTorch formulation it replaced (block_errors_torch);
//   - the roofline: the FLOPs and activations one FE needs (counted per mapping: each target
//     action's m networks over the tuples of the source action it maps to, the first layer on
//     the distinct source columns the state genes read), priced at this machine's FMA peak
//     (register-resident FMAs in the kernel's instruction set, measured here) and at the fastest
//     activation measured here on an L1-resident buffer, the kernel's or Eigen's packet tanh and
//     logistic; FE / roofline says how far the FE is from it;
//   - the one-sample-at-a-time loop (timed on 1,000 tuples, scaled to the full count).
// Then a whole GAME run of 240 FEs on MC3D at 20,000 tuples with the cache, on 1 thread and
// through fitness_batch on --threads threads; with --keepaway-search N, GAME with the Keepaway
// settings (population 100, 2000 FEs) on the Keepaway-sized task with N tuples, likewise.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <string>

#include <ATen/Parallel.h>
#include <torch/torch.h>

#include <fmt/format.h>

#include "experiments/bench/activation_ulps.h"
#include "experiments/bench/bench_options.h"
#include "experiments/bench/eigen_activations.h"
#include "fitness/mapped_fitness.h"
#include "fitness/network_kernel.h"
#include "search/game_search.h"
#include "search/genetic_operators.h"
#include "util/allocator.h"
#include "util/errors.h"

namespace {

using namespace game;

const char* const kUsage =
    "usage: bench_fitness [--threads 1] [--reps 20] [--kernel x86-64|avx2|avx512] [--keepaway-search TUPLES]\n"
    "       bench_fitness --activation-ulps LIMIT [--kernel ...]\n"
    "  The offline fitness's FE against this machine's roofline (FLOPs at the measured FMA peak,\n"
    "  tanh/logistic at the fastest of the kernel's and Eigen's), beside the LibTorch formulation\n"
    "  and a one-sample loop; then a GAME run of 240 FEs on MC3D (and with --keepaway-search N, the\n"
    "  Keepaway settings' 2000 FEs on N tuples), on 1 thread and on --threads.\n"
    "  --activation-ulps LIMIT: only the kernel's tanh and logistic against std::tanh and the exact\n"
    "  logistic over every float in [-LIMIT, LIMIT] (LIMIT 40: about a minute).\n";
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); }

TaskSpec synthetic_task(const std::string& name, int variables, int actions) {
  TaskSpec task{name, {}, {}};
  for (int j = 0; j < variables; ++j) task.state_variables.push_back({"v" + std::to_string(j), 0.0, 1.0});
  for (int a = 0; a < actions; ++a) task.actions.push_back("a" + std::to_string(a));
  return task;
}

// The networks the authors' grid chose on the Keepaway main job's D_target (docs/results.md,
// "Today's defaults, end to end": 76 networks, 42 of them (60, 60)), dealt out to the
// (action, variable) outputs in turn, so that every action has a mix like the whole's.
struct ArchitectureCount {
  std::vector<int> hidden;
  Activation activation;
  int networks;
};
const std::vector<ArchitectureCount> kKeepawayMainJobPicks = {
    {{60, 60}, Activation::Tanh, 24}, {{60, 60}, Activation::Relu, 18}, {{40, 40}, Activation::Tanh, 11},
    {{60}, Activation::Relu, 10},     {{40, 40}, Activation::Relu, 5},  {{60}, Activation::Tanh, 4},
    {{40}, Activation::Tanh, 2},      {{20, 20}, Activation::Logistic, 1}, {{40}, Activation::Relu, 1}};

TransitionBank mixed_bank(const TaskSpec& task, const std::vector<ArchitectureCount>& picks) {
  const int outputs = task.num_actions() * task.num_state_variables();
  std::vector<std::vector<int>> rows(picks.size());
  std::vector<int> left;
  for (const auto& p : picks) left.push_back(p.networks);
  if (std::accumulate(left.begin(), left.end(), 0) != outputs)
    throw ProgrammingError(fmt::format("bench_fitness: the picks hold {} networks, the task {}", std::accumulate(left.begin(), left.end(), 0), outputs));
  for (int k = 0, g = 0; k < outputs; ++k, g = (g + 1) % static_cast<int>(picks.size())) {
    while (left[static_cast<std::size_t>(g)] == 0) g = (g + 1) % static_cast<int>(picks.size());
    rows[static_cast<std::size_t>(g)].push_back(k);
    --left[static_cast<std::size_t>(g)];
  }
  std::vector<BankGroup> groups;
  for (std::size_t g = 0; g < picks.size(); ++g) {
    StackedMlp networks({task.num_state_variables(), picks[g].hidden, picks[g].activation}, static_cast<std::int64_t>(rows[g].size()));
    for (std::size_t r = 0; r < rows[g].size(); ++r) networks.initialize(static_cast<std::int64_t>(r), static_cast<std::uint64_t>(rows[g][r]));
    groups.push_back({networks, rows[g]});
  }
  return TransitionBank(task, std::move(groups));
}

// One architecture for every network, network k initialised with seed k.
TransitionBank random_bank(const TaskSpec& task, int hidden, Activation activation = Activation::Tanh) {
  return mixed_bank(task, {{{hidden}, activation, task.num_actions() * task.num_state_variables()}});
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

struct MachineRates {
  double gemm_flops_per_ms = 0;         // float GEMM, LibTorch, the bench's threads (for reference)
  double fma_flops_per_ms = 0;          // the kernel's instruction set at its FMA peak, one thread
  double activation_ns[3] = {0, 0, 0};  // the kernel's, per element, by Activation
  double eigen_ns[2] = {0, 0};          // Eigen's packet logistic and tanh, the same way
  const char* eigen_code = "";
  // The roofline's price of one activation: the fastest measured (ReLU: the kernel's).
  double fastest_ns(Activation a) const {
    const int k = static_cast<int>(a);
    return a == Activation::Relu ? activation_ns[k] : std::min(activation_ns[k], eigen_ns[k]);
  }
};

// ns per element of `activate` in place over an L1-resident buffer, the best of five.
template <typename Activate>
double activation_rate(const std::vector<float>& buffer, const Activate& activate) {
  const int passes = 1000;
  std::vector<float> x = buffer;
  activate(x.data(), static_cast<std::int64_t>(x.size()));
  double best = 1e300;
  for (int trial = 0; trial < 5; ++trial) {
    const auto start = Clock::now();
    for (int p = 0; p < passes; ++p) {
      if (p % 64 == 0) std::copy(buffer.begin(), buffer.end(), x.begin());  // keep tanh off its fixed point
      activate(x.data(), static_cast<std::int64_t>(x.size()));
    }
    best = std::min(best, ms_since(start) * 1e6 / (static_cast<double>(passes) * static_cast<double>(x.size())));
  }
  return best;
}

MachineRates measure_rates() {
  MachineRates r;
  const torch::Tensor a = torch::rand({1024, 1024}), b = torch::rand({1024, 1024});
  torch::Tensor c = torch::mm(a, b);
  const int reps = 5;
  for (int trial = 0; trial < 5; ++trial) {  // the best of five: a shared machine only slows a run down
    auto start = Clock::now();
    for (int i = 0; i < reps; ++i) c = torch::mm(a, b);
    r.gemm_flops_per_ms = std::max(r.gemm_flops_per_ms, 2.0 * 1024 * 1024 * 1024 * reps / ms_since(start));
    double flops = 0;
    start = Clock::now();
    kernel_fma_peak(20'000'000, &flops);
    r.fma_flops_per_ms = std::max(r.fma_flops_per_ms, flops / ms_since(start));
  }
  std::vector<float> buffer(8192);
  for (std::size_t i = 0; i < buffer.size(); ++i) buffer[i] = static_cast<float>(i % 97) / 24.0f - 2.0f;
  for (Activation act : {Activation::Logistic, Activation::Tanh, Activation::Relu})
    r.activation_ns[static_cast<int>(act)] = activation_rate(buffer, [&](float* x, std::int64_t n) { kernel_activate(act, x, n); });
  // Eigen at the kernel's width where the machine runs it (Eigen's AVX2 packets also on AVX-512).
  const bool avx2 = std::string(kernel_target()) != "x86-64";
  r.eigen_code = avx2 ? "AVX2 + FMA" : "x86-64";
  r.eigen_ns[0] = activation_rate(buffer, avx2 ? bench::eigen_avx2::logistic : bench::eigen_x86_64::logistic);
  r.eigen_ns[1] = activation_rate(buffer, avx2 ? bench::eigen_avx2::tanh : bench::eigen_x86_64::tanh);
  return r;
}

struct Work {
  double flops = 0, activations = 0;  // activations: tanh or logistic evaluations
  double activation_ms = 0;           // theirs at the machine's fastest rates
};

// What one FE of `mapping` needs: per target action a, n(b) tuples through a's m networks; the
// first layer on the distinct source columns (the kernel folds the rest), each later layer
// dense, the output layer, and the error (subtract, square, add).
Work fe_work(const MappedFitness& fitness, const TransitionBank& bank, const IntertaskMapping& mapping, const MachineRates& rates) {
  const int m = fitness.space().target_variables;
  std::vector<int> used(static_cast<std::size_t>(fitness.space().source_variables), 0);
  for (int g : mapping.state) used[static_cast<std::size_t>(g)] = 1;
  int distinct = 0;
  for (int u : used) distinct += u;
  Work w;
  for (int a = 0; a < fitness.space().target_actions; ++a) {
    const double rows = static_cast<double>(fitness.source_tuples(mapping.action[static_cast<std::size_t>(a)]));
    for (int j = 0; j < m; ++j) {
      const auto [g, row] = bank.locate(a, j);
      const Architecture& arch = bank.groups()[static_cast<std::size_t>(g)].networks.architecture();
      double flops = 2.0 * distinct * arch.hidden[0] + 3, acts = 0;
      for (std::size_t l = 0; l < arch.hidden.size(); ++l) {
        flops += 2.0 * arch.hidden[l] * (l + 1 < arch.hidden.size() ? arch.hidden[l + 1] : 1);
        // ReLU is one max per unit, done in registers as the layer is computed: a FLOP, not a
        // pass of the activation kernel (whose rate, a load and a store per element, it would
        // overstate); tanh and logistic cost the measured vectorised rate.
        if (arch.activation == Activation::Relu)
          flops += arch.hidden[l];
        else
          acts += arch.hidden[l];
      }
      w.flops += rows * flops;
      w.activations += rows * acts;
      w.activation_ms += rows * acts * rates.fastest_ns(arch.activation) * 1e-6;
    }
  }
  return w;
}

void bench_case(const char* label, const TransitionBank& bank, const TaskSpec& source, std::size_t tuples, int reps, const MachineRates& rates) {
  const TaskSpec& target = bank.task();
  const TransitionDataset data = random_source(source, tuples, 1);
  MappedFitness fitness(bank, data);
  Rng rng(2);
  std::vector<IntertaskMapping> mappings;
  Work work;
  for (int r = 0; r < reps; ++r) {
    mappings.push_back(random_mapping(fitness.space(), rng));
    const Work w = fe_work(fitness, bank, mappings.back(), rates);
    work.flops += w.flops / reps;
    work.activations += w.activations / reps;
    work.activation_ms += w.activation_ms / reps;
  }
  const int m = target.num_state_variables();
  auto torch_fe = [&](const IntertaskMapping& mapping) {
    double total = 0;
    for (int a = 0; a < fitness.space().target_actions; ++a) {
      const int b = mapping.action[static_cast<std::size_t>(a)];
      const auto sums = fitness.block_errors_torch(mapping.state, a, b);
      const double n = static_cast<double>(fitness.source_tuples(b));
      for (double s : sums) total += 1.0 - (n > 0 ? s / n : 1.0);
    }
    return total / (fitness.space().target_actions * m);
  };
  fitness.fitness_uncached(mappings[0]);  // warm up
  torch_fe(mappings[0]);
  double largest_gap = 0;
  for (const auto& mapping : mappings) largest_gap = std::max(largest_gap, std::abs(fitness.fitness_uncached(mapping) - torch_fe(mapping)));
  // Each the best of three rounds, alternating: a shared machine only slows a round down.
  double fe_ms = 1e300, torch_ms = 1e300;
  for (int round = 0; round < 3; ++round) {
    auto start = Clock::now();
    for (const auto& mapping : mappings) fitness.fitness_uncached(mapping);
    fe_ms = std::min(fe_ms, ms_since(start) / reps);
    start = Clock::now();
    for (const auto& mapping : mappings) torch_fe(mapping);
    torch_ms = std::min(torch_ms, ms_since(start) / reps);
  }
  const double gemm_ms = work.flops / rates.fma_flops_per_ms;
  const double act_ms = work.activation_ms;
  const double roofline_ms = gemm_ms + act_ms;

  // One sample at a time, the way a per-tuple loop calls the networks.
  const std::size_t sampled = std::min<std::size_t>(1000, tuples);
  const IntertaskMapping mapping = random_mapping(fitness.space(), rng);
  const auto start = Clock::now();
  double sink = 0;
  for (std::size_t i = 0; i < sampled; ++i) {
    std::vector<float> input(static_cast<std::size_t>(m));
    for (int j = 0; j < m; ++j) input[static_cast<std::size_t>(j)] = data.state(i, mapping.state[static_cast<std::size_t>(j)]);
    sink += bank.predict(torch::from_blob(input.data(), {1, m}, torch::kFloat32)).sum().item<float>();
  }
  const double loop_ms = ms_since(start) / static_cast<double>(sampled) * static_cast<double>(tuples);
  std::printf(
      "%-36s %8.2f ms/FE  (torch path %7.2f ms: %4.1fx)  roofline %6.2f ms = %6.1f MFLOP %5.2f ms + %5.2f M tanh/logistic %5.2f ms  "
      "FE/roofline %4.2fx  per-sample loop %7.0f ms (%.0fx)  |kernel - torch| %.1e%s\n",
      label, fe_ms, torch_ms, torch_ms / fe_ms, roofline_ms, work.flops * 1e-6, gemm_ms, work.activations * 1e-6, act_ms, fe_ms / roofline_ms,
      loop_ms, loop_ms / fe_ms, largest_gap, sink == 12345.0 ? " " : "");
}

// --activation-ulps: the kernel's tanh and logistic over every float in [-limit, limit].
int print_activation_errors(long limit) {
  const bench::ActivationErrors e = bench::measure_activation_errors(static_cast<float>(limit));
  std::printf(
      "kernel code %s, every float in [-%ld, %ld] (%.0f): tanh at most %.0f ulp from std::tanh (x = %.9g), %.2g absolute; "
      "logistic at most %.0f ulp where it is at least 0.25 (x = %.9g), %.2g absolute\n",
      kernel_target(), limit, limit, e.floats, e.tanh_ulps, e.tanh_at, e.tanh_abs, e.logistic_ulps, e.logistic_at, e.logistic_abs);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  int threads = 1, reps = 20;
  long keepaway_tuples = 0, ulps_limit = 0;
  const char* program = "bench_fitness";
  bench::parse_options(program, kUsage, argc, argv,
                       {{"--threads", [&](const std::string& v) { threads = static_cast<int>(bench::count_option(program, "--threads", v, 1, 256)); }},
                        {"--reps", [&](const std::string& v) { reps = static_cast<int>(bench::count_option(program, "--reps", v, 1, 100000)); }},
                        {"--keepaway-search",
                         [&](const std::string& v) { keepaway_tuples = bench::count_option(program, "--keepaway-search", v, 1, 100'000'000); }},
                        {"--activation-ulps",
                         [&](const std::string& v) { ulps_limit = bench::count_option(program, "--activation-ulps", v, 1, 1000); }},
                        {"--kernel", [&](const std::string& v) {
                           if (!set_kernel_target(v.c_str())) bench::refuse_option(program, "kernel code '" + v + "' does not run here");
                         }}});
  if (ulps_limit > 0) return print_activation_errors(ulps_limit);
  keep_freed_memory();
  at::set_num_threads(threads);
  std::printf("offline fitness, %d thread(s), %d repetitions, kernel code: %s\n", threads, reps, kernel_target());
  const MachineRates rates = measure_rates();
  std::printf(
      "this machine: FMA peak %.1f GFLOP/s (the kernel's code, one thread; LibTorch's 1024^3 GEMM %.1f); activations per element: "
      "kernel %.3f ns (logistic), %.3f ns (tanh), %.3f ns (relu); Eigen (%s) %.3f ns (logistic), %.3f ns (tanh)\n"
      "roofline = FLOPs at the FMA peak + tanh/logistic at the fastest of the kernel's and Eigen's\n",
      rates.fma_flops_per_ms * 1e-6, rates.gemm_flops_per_ms * 1e-6, rates.activation_ns[0], rates.activation_ns[1], rates.activation_ns[2],
      rates.eigen_code, rates.eigen_ns[0], rates.eigen_ns[1]);
  const TaskSpec mc2d{"mc2d", {{"x", 0, 1}, {"x_dot", 0, 1}}, {"Left", "Neutral", "Right"}};
  const TaskSpec mc3d{"mc3d", {{"x", 0, 1}, {"x_dot", 0, 1}, {"y", 0, 1}, {"y_dot", 0, 1}}, {"Neutral", "West", "East", "South", "North"}};
  bench_case("MC3D, 20,000 tuples", random_bank(mc3d, 20), mc2d, 20000, reps, rates);
  bench_case("MC3D, 20,000 tuples, ReLU networks", random_bank(mc3d, 20, Activation::Relu), mc2d, 20000, reps, rates);
  bench_case("MC3D, 100,000 tuples", random_bank(mc3d, 20), mc2d, 100000, reps, rates);
  const TaskSpec ka_source = synthetic_task("keepaway-3v2", 13, 3), ka_target = synthetic_task("keepaway-4v3", 19, 4);
  bench_case("Keepaway-sized, 100,000 tuples", random_bank(ka_target, 20), ka_source, 100000, std::max(3, reps / 4), rates);
  bench_case("Keepaway main job's picks, 32,000", mixed_bank(ka_target, kKeepawayMainJobPicks), ka_source, 32000, std::max(3, reps / 4), rates);

  // A whole GAME run with the cache: 240 FEs, paper settings, on one thread and through
  // fitness_batch on `threads` threads.
  const TransitionBank bank = random_bank(mc3d, 20);
  const TransitionDataset data = random_source(mc2d, 20000, 3);
  const int runs = 5;
  for (int t : {1, threads}) {
    double total = 0;
    for (int r = 0; r < runs; ++r) {
      MappedFitness fitness(bank, data);
      fitness.set_threads(t);
      const auto start = Clock::now();
      GameSearch(GameSettings{}).run(fitness, 240, static_cast<std::uint64_t>(r));
      total += ms_since(start);
    }
    std::printf("GAME, 240 FEs, MC3D, 20,000 tuples, cached, fitness on %d thread(s): %.1f ms per run (mean of %d)\n", t, total / runs, runs);
    if (threads == 1) break;
  }

  // With --keepaway-search N: GAME with the Keepaway settings (population 100, 2000 FEs) on the
  // Keepaway-sized task with N source tuples, one thread against --threads, the same result.
  if (keepaway_tuples > 0) {
    const TaskSpec source = synthetic_task("keepaway-3v2", 13, 3), target = synthetic_task("keepaway-4v3", 19, 4);
    const TransitionBank ka_bank = random_bank(target, 20);
    const TransitionDataset ka_data = random_source(source, static_cast<std::size_t>(keepaway_tuples), 4);
    double first_fitness = 0;
    for (int t : {1, threads}) {
      MappedFitness fitness(ka_bank, ka_data);
      fitness.set_threads(t);
      const auto start = Clock::now();
      const SearchResult r = GameSearch(GameSettings{100, 0.8, 0.04, CrossoverKind::Fusion, 10, 5}).run(fitness, 2000, 1);
      const double ms = ms_since(start);
      if (t == 1) first_fitness = r.fitness;
      std::printf(
          "GAME, Keepaway settings, 2000 FEs, Keepaway-sized, %ld tuples, fitness on %d thread(s): %.2f s (%ld blocks computed; best %.12f%s)\n",
          keepaway_tuples, t, ms / 1000, fitness.blocks_computed(), r.fitness,
          t == 1 ? "" : (r.fitness == first_fitness ? ", the same as one thread" : ", DIFFERS from one thread"));
      if (threads == 1) break;
    }
  }
  return 0;
}
