// Sarsa(lambda) updates checked against hand-worked numbers on a two-tile problem, plus the
// SMDP discount, the trace cut-off and the action selection rules.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>

#include "envs/environment.h"
#include "rl/episode_runner.h"
#include "rl/per_variable_tile_coder.h"
#include "rl/sarsa_lambda.h"
#include "util/errors.h"

namespace game {
namespace {

// One variable, one tiling of two tiles: s < 0.5 is feature 0, s >= 0.5 feature 1.
std::shared_ptr<const TileCoder> two_tiles() {
  return std::make_shared<PerVariableTileCoder>(TileCodingSpec{TileCodingSpec::Layout::PerVariable, 1, {2}, 0});
}

double w(const SarsaLambda& agent, int action, int feature) {
  return agent.weights()[static_cast<std::size_t>(action) * agent.coder().num_features() + static_cast<std::size_t>(feature)];
}

TEST(SarsaLambda, UpdatesMatchHandWorkedExample) {
  SarsaSettings s{0.5, 0.5, 0.9, 0.0, 0.0};
  SarsaLambda agent(two_tiles(), 2, s, 11);
  const double left = 0.2, right = 0.7;
  const int a0 = agent.begin_episode(&left);
  const int a1 = agent.step(-1.0, &right);
  // delta = -1 + 0.9 * 0 - 0; w(a0, f0) = 0.5 * -1; trace (a0, f0) -> 0.45.
  EXPECT_DOUBLE_EQ(w(agent, a0, 0), -0.5);
  const int b = agent.step(-1.0, &left);
  EXPECT_EQ(b, 1 - a0);  // greedy: Q(f0, a0) = -0.5 < 0
  // delta = -1 + 0.9 * Q(f0, b) - Q(f1, a1) = -1.
  EXPECT_DOUBLE_EQ(w(agent, a1, 1), -0.5);
  EXPECT_DOUBLE_EQ(w(agent, a0, 0), -0.5 - 0.5 * 0.45);
  agent.end_episode(5.0);
  // delta = 5 - Q(f0, b) = 5; traces: (b, f0) 1, (a1, f1) 0.45, (a0, f0) 0.2025.
  EXPECT_DOUBLE_EQ(w(agent, b, 0), 2.5);
  EXPECT_DOUBLE_EQ(w(agent, a1, 1), -0.5 + 2.5 * 0.45);
  EXPECT_DOUBLE_EQ(w(agent, a0, 0), -0.725 + 2.5 * 0.2025);
  EXPECT_EQ(agent.live_traces(), 0u);
}

TEST(SarsaLambda, AlphaIsSharedAmongActiveTiles) {
  auto coder = std::make_shared<PerVariableTileCoder>(TileCodingSpec{TileCodingSpec::Layout::PerVariable, 4, {3}, 0});
  SarsaLambda agent(coder, 1, {0.4, 0.0, 1.0, 0.0, 0.0}, 1);
  const double s = 0.5;
  agent.begin_episode(&s);
  agent.end_episode(1.0);
  EXPECT_NEAR(agent.q_value(&s, 0), 0.4, 1e-12);  // 4 tiles, each moved by 0.4 / 4
}

TEST(SarsaLambda, SmdpTransitionDiscountsByGammaToTheDuration) {
  SarsaSettings s{0.5, 0.5, 0.9, 0.0, 0.0};
  SarsaLambda agent(two_tiles(), 2, s, 3);
  auto& weights = agent.mutable_weights();
  const std::size_t features = agent.coder().num_features();
  weights[1] = weights[features + 1] = 2.0;  // Q(f1, any) = 2
  const double left = 0.2, right = 0.7;
  const int a0 = agent.begin_episode(&left);
  agent.step(-3.0, &right, 3);
  const double delta = -3.0 + 0.729 * 2.0;
  EXPECT_NEAR(w(agent, a0, 0), 0.5 * delta, 1e-12);
  // The trace of (a0, f0) decayed by gamma^3 * lambda: a terminal reward of 1 shows it.
  const double before = w(agent, a0, 0);
  agent.end_episode(0.0);
  const double q_next = 2.0 + 0.5 * 0.0;  // Q(f1, a1) unchanged by the first update
  EXPECT_NEAR(w(agent, a0, 0) - before, 0.5 * (0.0 - q_next) * 0.729 * 0.5, 1e-12);
}

TEST(SarsaLambda, TraceCutoffBoundsLiveTraces) {
  auto coder = std::make_shared<PerVariableTileCoder>(TileCodingSpec{TileCodingSpec::Layout::PerVariable, 1, {1000}, 0});
  SarsaLambda agent(coder, 1, {0.1, 0.5, 1.0, 0.0, 0.1}, 1);
  double s = 0.0005;
  agent.begin_episode(&s);
  for (int i = 1; i < 100; ++i) {
    s = (i + 0.5) / 1000.0;  // a new tile every step
    agent.step(-1.0, &s);
    // 1 -> 0.5 -> 0.25 -> 0.125 -> dropped: at most 4 live
    EXPECT_LE(agent.live_traces(), 4u);
  }
  EXPECT_EQ(agent.live_traces(), 4u);
}

TEST(SarsaLambda, TiesAreBrokenUniformly) {
  SarsaLambda agent(two_tiles(), 3, {0.1, 0.0, 1.0, 0.0, 0.01}, 5);
  std::array<int, 3> counts{};
  const double s = 0.3;
  for (int i = 0; i < 3000; ++i) ++counts[static_cast<std::size_t>(agent.choose_action(&s))];
  for (int c : counts) EXPECT_NEAR(c, 1000, 120);
}

TEST(SarsaLambda, EpsilonGreedyExploresAtTheConfiguredRate) {
  SarsaLambda agent(two_tiles(), 3, {0.1, 0.0, 1.0, 0.3, 0.01}, 5);
  agent.mutable_weights()[0] = 1.0;  // action 0 best at feature 0
  int others = 0;
  const double s = 0.3;
  for (int i = 0; i < 10000; ++i) others += agent.choose_action(&s) != 0;
  EXPECT_NEAR(others / 10000.0, 0.2, 0.015);  // epsilon * 2/3
}

TEST(SarsaLambda, SameSeedSameChoices) {
  SarsaLambda a(two_tiles(), 3, {0.1, 0.0, 1.0, 0.5, 0.01}, 42), b(two_tiles(), 3, {0.1, 0.0, 1.0, 0.5, 0.01}, 42);
  const double s = 0.3;
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.choose_action(&s), b.choose_action(&s));
}

TEST(SarsaLambda, NoLearningLeavesWeightsAlone) {
  SarsaLambda agent(two_tiles(), 2, {0.5, 0.9, 1.0, 0.0, 0.01}, 1);
  agent.set_learning(false);
  const double s = 0.2;
  agent.begin_episode(&s);
  agent.step(-1.0, &s);
  agent.end_episode(-1.0);
  for (double weight : agent.weights()) EXPECT_EQ(weight, 0.0);
}

TEST(SarsaSettings, RejectsOutOfRangeValues) {
  EXPECT_THROW((SarsaSettings{0.0, 0.9, 1.0, 0.0, 0.01}.validate()), InputError);
  EXPECT_THROW((SarsaSettings{0.5, 1.1, 1.0, 0.0, 0.01}.validate()), InputError);
  EXPECT_THROW((SarsaSettings{0.5, 0.9, -0.1, 0.0, 0.01}.validate()), InputError);
  EXPECT_THROW((SarsaSettings{0.5, 0.9, 1.0, 2.0, 0.01}.validate()), InputError);
  EXPECT_THROW(SarsaLambda(two_tiles(), 0, {}, 1), InputError);
}

// One step from p = 0.2 to p = 0.7 with reward -1, then the episode stops: terminated (the
// goal) or truncated (the step limit, not terminal).
class OneStepTask final : public Environment {
 public:
  explicit OneStepTask(bool terminal) : terminal_(terminal) {}
  const TaskSpec& spec() const override { return spec_; }
  std::vector<double> reset(std::uint64_t) override { return {0.2}; }
  std::vector<double> reset_to(const std::vector<double>& s) override { return s; }
  void step_into(int, StepResult& out) override {
    out.observation = {0.7};
    out.reward = -1;
    out.terminated = terminal_;
    out.truncated = !terminal_;
  }

 private:
  bool terminal_;
  TaskSpec spec_{"one-step", {{"p", 0.0, 1.0}}, {"A", "B"}};
};

// With a prior of 4 everywhere and alpha 0.5, lambda 0, gamma 1: a truncated episode
// bootstraps, delta = -1 + Q(0.7, a') - Q(0.2, a) = -1, so Q(0.2, a) = 3.5; a terminated one
// does not, delta = -1 - 4, so Q(0.2, a) = 1.5. The action not taken keeps 4.
TEST(EpisodeRunner, TruncatedEpisodesBootstrapAndTerminatedOnesDoNot) {
  for (const bool terminal : {false, true}) {
    SarsaLambda agent(two_tiles(), 2, {0.5, 0.0, 1.0, 0.0, 0.0}, 3);
    agent.set_prior([](const double*, double* out) { out[0] = out[1] = 4.0; });
    OneStepTask task(terminal);
    const EpisodeResult r = run_episode(task, agent, 0);
    EXPECT_EQ(r.steps, 1);
    EXPECT_EQ(r.terminated, terminal);
    const double start = 0.2;
    const double q0 = agent.q_value(&start, 0), q1 = agent.q_value(&start, 1);
    EXPECT_DOUBLE_EQ(std::min(q0, q1), terminal ? 1.5 : 3.5) << (terminal ? "terminated" : "truncated");
    EXPECT_DOUBLE_EQ(std::max(q0, q1), 4.0);
  }
}

}  // namespace
}  // namespace game
