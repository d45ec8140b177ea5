// Keepers learning for simulated hours, or until the mean episode of a window passes a
// threshold (the 4v3 transfer trials' criterion).

#include <gtest/gtest.h>

#include "envs/keepaway/keepaway_config.h"
#include "envs/keepaway/keepaway_decision_process.h"
#include "rl/learning_defaults.h"
#include "transfer/decider_learning.h"
#include "util/errors.h"
#include "util/random.h"

namespace game {
namespace {

SarsaDeciders fresh_keepers(const DecisionProcess& task) {
  const auto d = learning_defaults(task.spec());
  return SarsaDeciders(task, d.tile_coding, d.sarsa, /*shared=*/true, 3);
}

// A keeper's reward (and SMDP duration) is the cycles since its own last decision, not since the
// episode's start or since another keeper's decision: keeper 0 decides first at cycle 5 (keeper
// 1 at 0 and 9), again at 12 and the episode ends at 20, so its updates are rewards 7 and 8,
// exactly those of one Sarsa(lambda) agent stepped by hand.
TEST(DeciderLearning, AKeepersRewardCountsFromItsOwnLastDecision) {
  keepaway::KeepawayDecisionProcess task(keepaway::parse_keepaway_name("keepaway-3v2"));
  const TaskSpec& spec = task.spec();
  auto d = learning_defaults(spec);
  d.sarsa.epsilon = 0;
  SarsaDeciders keepers(task, d.tile_coding, d.sarsa, /*shared=*/false, 11);
  SarsaLambda by_hand(std::shared_ptr<const TileCoder>(make_tile_coder(d.tile_coding)), spec.num_actions(), d.sarsa, derive_seed(11, 0));
  auto state = [&](double t) {  // a distinct state each time, inside the bounds
    std::vector<double> raw(static_cast<std::size_t>(spec.num_state_variables()));
    for (std::size_t j = 0; j < raw.size(); ++j)
      raw[j] = spec.state_variables[j].low + (spec.state_variables[j].high - spec.state_variables[j].low) * (0.1 + 0.08 * t + 0.01 * static_cast<double>(j));
    return raw;
  };
  keepers.begin_episode();
  keepers.choose(1, state(0), 0);
  keepers.choose(0, state(1), 5);
  keepers.choose(1, state(2), 9);
  keepers.choose(0, state(3), 12);
  keepers.end_episode(20, /*truncated=*/false);
  by_hand.begin_episode(spec.scaled(state(1)).data());
  by_hand.step(7.0, spec.scaled(state(3)).data(), 7);
  by_hand.end_episode(8.0, 8);
  EXPECT_EQ(keepers.agent(0).weights(), by_hand.weights());
  bool learned = false;
  for (double w : by_hand.weights()) learned = learned || w != 0.0;
  EXPECT_TRUE(learned);  // the comparison is of updated weights, not of two zero tables
}

TEST(DeciderLearning, RunsTheSimulatedBudgetOrTheEpisodeCap) {
  keepaway::KeepawayDecisionProcess task(keepaway::parse_keepaway_name("keepaway-3v2"));
  SarsaDeciders keepers = fresh_keepers(task);
  const auto r = learn_deciders(task, keepers, {0.05, std::nullopt, std::nullopt, 10}, 7);
  EXPECT_GE(r.simulated_hours(), 0.05);
  EXPECT_LT(r.simulated_hours() - r.seconds.back() / 3600, 0.05);  // the last episode started within the budget
  EXPECT_FALSE(r.hours_to_threshold);
  double sum = 0;
  for (double s : r.seconds) sum += s;
  EXPECT_NEAR(r.simulated_hours(), sum / 3600, 1e-12);
  SarsaDeciders capped = fresh_keepers(task);
  EXPECT_EQ(learn_deciders(task, capped, {1.0, 25L, std::nullopt, 10}, 7).seconds.size(), 25u);
}

TEST(DeciderLearning, StopsWhenTheWindowsMeanPassesTheThreshold) {
  keepaway::KeepawayDecisionProcess task(keepaway::parse_keepaway_name("keepaway-3v2"));
  SarsaDeciders keepers = fresh_keepers(task);
  // 3 s is below what fresh 3v2 keepers keep the ball (random keepers: 5.5 s): the first full
  // window passes it.
  const auto r = learn_deciders(task, keepers, {1.0, std::nullopt, 3.0, 20}, 7);
  ASSERT_TRUE(r.hours_to_threshold);
  EXPECT_EQ(*r.hours_to_threshold, r.simulated_hours());
  EXPECT_GT(r.mean_seconds(r.seconds.size() - 20, r.seconds.size()), 3.0);
  EXPECT_LE(r.seconds.size(), 40u);
  // An unreachable threshold runs the whole budget.
  SarsaDeciders again = fresh_keepers(task);
  const auto never = learn_deciders(task, again, {0.05, std::nullopt, 1000.0, 20}, 7);
  EXPECT_FALSE(never.hours_to_threshold);
  EXPECT_GE(never.simulated_hours(), 0.05);
  EXPECT_THROW(learn_deciders(task, again, {0.0, std::nullopt, std::nullopt, 20}, 7), InputError);
  EXPECT_THROW(learn_deciders(task, again, {1.0, std::nullopt, 3.0, 0}, 7), InputError);
}

}  // namespace
}  // namespace game
