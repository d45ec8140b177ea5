// Keepaway simulation speed, one core: simulated seconds per CPU second ("x_real_time").
//   build/bench_keepaway
// Goals: at least 5000x real time in 3v2 with hand-coded keepers (issue 6); at least 10,000x in
// the default perception, every player on its own world model (issue 27). The last task is the
// exact state ("full" perception), the simulation before perception, for comparison.

#include <benchmark/benchmark.h>

#include "envs/keepaway/keepaway_config.h"
#include "envs/keepaway/keepaway_decision_process.h"
#include "envs/keepaway/keeper_policy.h"
#include "rl/learning_defaults.h"
#include "rl/sarsa_deciders.h"

namespace game::keepaway {
namespace {

const char* const kTasks[] = {"keepaway-3v2", "keepaway-3v2-20x20", "keepaway-4v3", "keepaway-3v2-20x20-full"};
const char* const kPolicies[] = {"random", "hold", "handcoded", "learning"};

// Arguments: task index, policy index ("learning": independent Sarsa keepers, learning on).
void BM_KeepawayEpisodes(benchmark::State& state) {
  KeepawayDecisionProcess process(parse_keepaway_name(kTasks[state.range(0)]));
  KeepawaySmdp& task = process.smdp();
  const std::string policy_name = kPolicies[state.range(1)];
  std::unique_ptr<KeeperPolicy> policy;
  if (policy_name == "learning") {
    const auto d = learning_defaults(task.spec());
    policy = std::make_unique<SarsaDeciders>(process, d.tile_coding, d.sarsa, false, 1);
  } else {
    policy = make_fixed_policy(policy_name, task, 1);
  }
  state.SetLabel(std::string(kTasks[state.range(0)]) + " " + policy_name);
  double simulated = 0;
  std::uint64_t episode = 0;
  for (auto _ : state) simulated += run_keepaway_episode(process, *policy, ++episode).seconds;
  state.counters["x_real_time"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["episode_s"] = benchmark::Counter(simulated / static_cast<double>(episode));
}
BENCHMARK(BM_KeepawayEpisodes)->ArgsProduct({{0, 1, 2, 3}, {0, 1, 2, 3}})->MinTime(1.0)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace game::keepaway

BENCHMARK_MAIN();
