// The decision process of every registered task and the collection over it: Mountain Car's
// datasets are the step loop's, tuple for tuple; Keepaway's per-cycle tuples are the keepaway
// data miner's (the controlling keeper's view at the cycle's start and end); its decision tuples
// last from a keeper's decision to its next and are rewarded by that time; version 1 dataset
// files still load.

#include <gtest/gtest.h>

#include <torch/serialize.h>
#include <torch/torch.h>

#include "data/collect.h"
#include "data/dataset_file.h"
#include "envs/keepaway/keepaway_config.h"
#include "envs/keepaway/keepaway_decision_process.h"
#include "envs/keepaway/keeper_policy.h"
#include "envs/registry.h"
#include "rl/episode_runner.h"
#include "rl/task_json.h"
#include "test_support.h"
#include "util/atomic_file.h"
#include "util/errors.h"

namespace game {
namespace {

TEST(DecisionProcess, EveryRegisteredTaskMakesOne) {
  auto mc = make_decision_process("mc3d");
  EXPECT_STREQ(mc->kind(), "mdp");
  EXPECT_EQ(mc->num_deciders(), 1);
  mc->reset(3);
  EXPECT_EQ(mc->decider(), 0);
  EXPECT_EQ(mc->state().size(), 4u);
  mc->act(2);
  EXPECT_EQ(mc->time(), 1);
  auto k = make_decision_process("keepaway-4v3");
  EXPECT_STREQ(k->kind(), "smdp");
  EXPECT_STREQ(k->time_unit(), "cycle");
  EXPECT_EQ(k->num_deciders(), 4);
  k->reset(3);
  EXPECT_GE(k->decider(), 0);
  EXPECT_EQ(k->state().size(), 19u);
  EXPECT_THROW(make_decision_process("mc4d"), InputError);
  EXPECT_THROW(make_decision_process("keepaway-3v3"), InputError);
}

TEST(Collect, MountainCarThroughTheDecisionProcessIsTheStepLoop) {
  // The plain step loop: episode i from its own start seed, its random actions from its own
  // stream (so episodes are independent work), one tuple a step.
  const std::uint64_t seed = 11;
  auto env = make_environment("mc2d", {300});
  TransitionDataset expected;
  StepResult step;
  for (int i = 0; i < 3; ++i) {
    Rng actions(derive_seed(seed, RandomDecisions::kRandomActionStream, static_cast<std::uint64_t>(i)));
    std::vector<double> state = env->reset(derive_seed(seed, kEpisodeStream, static_cast<std::uint64_t>(i)));
    while (true) {
      const int a = static_cast<int>(actions.below(3));
      env->step_into(a, step);
      expected.add(state, a, step.reward, step.observation, step.terminated);
      if (step.terminated || step.truncated) break;
      state = step.observation;
    }
  }
  const TransitionDataset got = collect_random(*env, 3, seed);
  EXPECT_EQ(got.states, expected.states);
  EXPECT_EQ(got.actions, expected.actions);
  EXPECT_EQ(got.rewards, expected.rewards);
  EXPECT_EQ(got.next_states, expected.next_states);
  EXPECT_EQ(got.terminated, expected.terminated);
  EXPECT_EQ(got.durations, std::vector<std::int64_t>(got.size(), 1));
  // The per-cycle cut is the same thing for an MDP.
  auto process = make_decision_process("mc2d", {300});
  RandomDecisions random(3, seed);
  const TransitionDataset cycles = collect(*process, random, {3, 0.0, seed, TransitionKind::Cycle, "random"});
  EXPECT_EQ(cycles.states, expected.states);
  EXPECT_EQ(cycles.terminated, expected.terminated);
}

TEST(Collect, KeepawayCycleTuplesAreTheControllingKeepersViewAtTheCyclesStartAndEnd) {
  keepaway::KeepawayConfig config = keepaway::parse_keepaway_name("keepaway-3v2");
  config.noise = false;
  keepaway::KeepawayDecisionProcess process(config);
  std::vector<std::vector<double>> before, after;
  std::vector<int> keepers, actions;
  process.set_base_step_observer([&](const BaseStepTransition& t) {
    keepers.push_back(t.decider);
    actions.push_back(t.action);
    before.push_back(*t.state);
    after.push_back(*t.next_state);
  });
  // Keeper 0 at the ball, keeper 1 open 8 m away, the takers far off.
  process.smdp().reset_to({{10, 10}, {18, 10}, {10, 18}, {2, 2}, {2, 3}}, {10.7, 10}, 1);
  ASSERT_EQ(process.decider(), 0);
  const std::vector<double> decision_state = process.state();
  process.act(0);  // hold: one cycle in control
  ASSERT_EQ(keepers.size(), 1u);
  EXPECT_EQ(keepers[0], 0);
  EXPECT_EQ(actions[0], 0);
  EXPECT_EQ(before[0], decision_state);
  std::vector<double> now;
  process.observe(0, now);
  EXPECT_EQ(after[0], now);  // keeper 0's view after the cycle
  ASSERT_EQ(process.decider(), 0);
  process.act(1);  // pass to the nearest teammate
  ASSERT_GE(keepers.size(), 2u);
  EXPECT_EQ(actions[1], 1);
  EXPECT_EQ(before[1], after[0]);                     // the next cycle starts where the last one ended
  for (std::size_t i = 2; i < keepers.size(); ++i) {  // a repositioning kick repeats the pass, each cycle from the last
    EXPECT_EQ(keepers[i], keepers[i - 1]);
    EXPECT_EQ(before[i], after[i - 1]);
  }
}

TEST(Collect, KeepawayDecisionTuplesLastUntilTheSameKeepersNextDecision) {
  auto process = make_decision_process("keepaway-3v2");
  RandomDecisions random(3, 4);
  const TransitionDataset data = collect(*process, random, {30, 0.0, 4, TransitionKind::Decision, "random"});
  EXPECT_EQ(data.episodes, 30);
  EXPECT_EQ(data.transition, "decision");
  ASSERT_GT(data.size(), 60u);
  long terminal = 0;
  for (std::size_t i = 0; i < data.size(); ++i) {
    EXPECT_GE(data.durations[i], 1);
    EXPECT_EQ(data.rewards[i], static_cast<float>(data.durations[i]));  // +1 a cycle in possession
    terminal += data.terminated[i];
  }
  EXPECT_GE(terminal, 30);  // every episode ends every keeper's last decision
  // Simulated hours as the limit instead: stops after the episode that passes it.
  RandomDecisions again(3, 4);
  const TransitionDataset timed = collect(*process, again, {0, 0.01, 4, TransitionKind::Cycle, "random"});
  EXPECT_GT(timed.episodes, 1);
  EXPECT_THROW(collect(*make_decision_process("mc2d"), again, {0, 1.0, 4, TransitionKind::Cycle, "random"}), InputError);
  EXPECT_THROW(collect(*process, again, {0, 0.0, 4, TransitionKind::Cycle, "random"}), InputError);
}

TEST(DatasetFile, VersionOneFilesLoadWithUnitDurations) {
  testing::ScratchDir dir;
  auto env = make_environment("mc2d", {50});
  TransitionDataset data = collect_random(*env, 1, 2);
  save_dataset(dir.file("v2.pt"), data);
  // Rewrite it as version 1 wrote it: no durations, no transition.
  const std::string bytes = read_file(dir.file("v2.pt"));
  auto dict = torch::pickle_load(std::vector<char>(bytes.begin(), bytes.end())).toGenericDict();
  (void)dict.erase("durations");
  auto meta = nlohmann::json::parse(dict.at("meta").toStringRef());
  meta["version"] = 1;
  meta.erase("transition");
  dict.insert_or_assign("meta", meta.dump());
  const auto out = torch::pickle_save(c10::IValue(dict));
  write_file_atomically(dir.file("v1.pt"), std::string(out.begin(), out.end()), true);
  const TransitionDataset old = load_dataset(dir.file("v1.pt"));
  EXPECT_EQ(old.states, data.states);
  EXPECT_EQ(old.durations, std::vector<std::int64_t>(data.size(), 1));
  EXPECT_EQ(old.transition, "decision");
  meta["version"] = 3;
  dict.insert_or_assign("meta", meta.dump());
  const auto future = torch::pickle_save(c10::IValue(dict));
  write_file_atomically(dir.file("v3.pt"), std::string(future.begin(), future.end()), true);
  EXPECT_THROW(load_dataset(dir.file("v3.pt")), IoError);
}

}  // namespace
}  // namespace game
