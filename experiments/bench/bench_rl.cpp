// Environment and Sarsa(lambda) throughput on Mountain Car 3D, one core.
//   build/bench_rl            (items_per_second = steps per second)
// Goal (issue 2): at least 1 million Sarsa(lambda) steps/s at lambda 0.99 with 8 tilings.

#include <benchmark/benchmark.h>

#include "envs/mountain_car.h"
#include "rl/episode_runner.h"
#include "rl/learning_defaults.h"
#include "util/random.h"

namespace game {
namespace {

void BM_Mc3dEnvironmentStep(benchmark::State& state) {
  MountainCar car(MountainCarConfig::mc3d());
  Rng rng(1);
  StepResult result;
  car.reset(1);
  std::uint64_t episode = 0;
  for (auto _ : state) {
    car.step_into(static_cast<int>(rng.below(5)), result);
    if (result.terminated || result.truncated) car.reset(++episode);
    benchmark::DoNotOptimize(result.observation.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Mc3dEnvironmentStep);

// Whole learning steps: environment step, scaling, tile coding, epsilon-greedy over 5 actions,
// the TD update over all live traces. Argument: trace cut-off x 1e4.
void BM_Mc3dSarsaLambdaStep(benchmark::State& state) {
  MountainCar car(MountainCarConfig::mc3d());
  auto d = learning_defaults(car.spec());  // lambda 0.99, 8 tilings, alpha 0.75, epsilon 0.01
  d.sarsa.trace_cutoff = static_cast<double>(state.range(0)) * 1e-4;
  SarsaLambda agent(std::shared_ptr<const TileCoder>(make_tile_coder(d.tile_coding)), car.num_actions(), d.sarsa, 7);
  // Warm up on a few episodes so the value function and the trace counts are those of learning.
  train_agent(car, agent, 20, 3);
  std::vector<double> scaled(4);
  StepResult result;
  car.spec().scale(car.reset(100).data(), scaled.data());
  int action = agent.begin_episode(scaled.data());
  std::uint64_t episode = 100;
  std::size_t traces = 0;
  for (auto _ : state) {
    car.step_into(action, result);
    if (result.terminated || result.truncated) {
      agent.end_episode(result.reward);
      car.spec().scale(car.reset(++episode).data(), scaled.data());
      action = agent.begin_episode(scaled.data());
      continue;
    }
    car.spec().scale(result.observation.data(), scaled.data());
    action = agent.step(result.reward, scaled.data());
    traces += agent.live_traces();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["live_traces"] = benchmark::Counter(static_cast<double>(traces) / static_cast<double>(state.iterations()));
}
BENCHMARK(BM_Mc3dSarsaLambdaStep)->Arg(100)->Arg(10);

}  // namespace
}  // namespace game

BENCHMARK_MAIN();
