// The H5 study's offline scores and statistics on constructed cases: the transferred-value
// score against a hand computation, greedy model rollouts (termination, the step cap, the
// expected return of a probabilistic end), the learned termination, the non-separable
// objectives' refusal of single action scores, Spearman's rho with ties against values from a
// scipy.stats.spearmanr run (scipy 1.10.1, hard-coded: held out from rank_sum_test's cases),
// and the bootstrap interval.

#include <gtest/gtest.h>

#include <cmath>

#include "objectives/model_rollout_score.h"
#include "objectives/rollout_task.h"
#include "objectives/transferred_value_score.h"
#include "stats/bootstrap.h"
#include "stats/summary.h"
#include "util/errors.h"

namespace game {
namespace {

TaskSpec toy_task() { return {"toy", {{"p", 0, 1}, {"q", 0, 1}}, {"A", "B"}}; }

// Q(s, A) = k s_p, Q(s, B) = 2 k s_q with k = 1 + the mapping's first action gene.
MappingValues toy_values() {
  return [](const IntertaskMapping& m) -> QPrior {
    const double k = 1 + m.action[0];
    return [k](const double* s, double* out) {
      out[0] = k * s[0];
      out[1] = 2 * k * s[1];
    };
  };
}

TransitionDataset toy_data() {
  TransitionDataset d;
  d.task = toy_task();
  d.add({0.2, 0.4}, 0, 1, {0.6, 0.1}, false, 1);
  d.add({0.5, 0.3}, 1, -1, {0.1, 0.9}, false, 2);
  d.add({0.9, 0.9}, 0, 2, {1, 1}, true, 1);
  return d;
}

const MappingSpace kSpace{2, 2, 2, 2};

TEST(TransferredValueScore, EqualsTheHandComputedBellmanResidual) {
  // The dataset stores floats: agreement to float rounding.
  const double tol = 1e-6;
  TransferredValueScore score(kSpace, toy_data(), toy_values(), 0.5);
  // k = 1: deltas 1 + 0.5 * 0.6 - 0.2 = 1.1; -1 + 0.5^2 * 1.8 - 0.6 = -1.15; 2 - 0.9 = 1.1 (terminal).
  EXPECT_NEAR(score.mean_squared_residual({{0, 1}, {0, 1}}), (1.21 + 1.3225 + 1.21) / 3, tol);
  // k = 2: 1 + 0.6 - 0.4 = 1.2; -1 + 0.25 * 3.6 - 1.2 = -1.3; 2 - 1.8 = 0.2.
  EXPECT_NEAR(score.mean_squared_residual({{0, 1}, {1, 1}}), (1.44 + 1.69 + 0.04) / 3, tol);
  EXPECT_NEAR(score.fitness({{0, 1}, {1, 1}}), -(1.44 + 1.69 + 0.04) / 3, tol);  // higher is better
  EXPECT_EQ(score.fitness_batch({{{0, 1}, {0, 1}}, {{0, 1}, {1, 1}}}),
            (std::vector<double>{score.fitness({{0, 1}, {0, 1}}), score.fitness({{0, 1}, {1, 1}})}));
  EXPECT_EQ(TransferredValueScore(kSpace, toy_data(), toy_values(), 0.5, 2, 7).tuples(), 2u);
  EXPECT_THROW(TransferredValueScore(kSpace, toy_data(), toy_values(), 1.5), InputError);
  // Not a sum over action genes: MASTER and exact-actions are told so.
  EXPECT_THROW(score.action_score({0, 1}, 0, 0), InputError);
}

// p moves by +0.1 under B and -0.1 under A; the episode ends at p >= 0.5.
StepModel toy_model() {
  return [](const std::vector<double>& states, const std::vector<int>& actions, std::vector<double>& next) {
    next = states;
    for (std::size_t i = 0; i < actions.size(); ++i) next[2 * i] += actions[i] == 1 ? 0.1 : -0.1;
  };
}

RolloutTask toy_rollout(std::vector<double> starts, int horizon, TerminationModel end) {
  RolloutTask t;
  t.variables = 2;
  t.actions = 2;
  t.starts = std::move(starts);
  t.reward = -1;
  t.termination = std::move(end);
  t.horizon = horizon;
  return t;
}

TEST(ModelRollout, StopsAtTerminationAndRespectsTheStepCap) {
  const TerminationModel at_half = [](const double* s) { return s[0] >= 0.5 - 1e-9 ? 1.0 : 0.0; };
  const QPrior prefer_b = [](const double*, double* out) { out[0] = 0, out[1] = 1; };
  const QPrior prefer_a = [](const double*, double* out) { out[0] = 1, out[1] = 0; };
  // From p = 0 and p = 0.3 under B: 5 and 2 steps to p = 0.5, then stopped.
  RolloutResult r = greedy_rollouts(toy_rollout({0.0, 0.5, 0.3, 0.5}, 20, at_half), toy_model(), prefer_b);
  EXPECT_EQ(r.steps, (std::vector<int>{5, 2}));
  EXPECT_DOUBLE_EQ(r.mean_return, -3.5);
  // Under A it never ends: cut at the horizon.
  r = greedy_rollouts(toy_rollout({0.3, 0.5}, 7, at_half), toy_model(), prefer_a);
  EXPECT_EQ(r.steps, (std::vector<int>{7}));
  EXPECT_DOUBLE_EQ(r.mean_return, -7);
  // Ties go to the lowest action (A).
  EXPECT_EQ(greedy_rollouts(toy_rollout({0.3, 0.5}, 4, at_half), toy_model(), [](const double*, double* o) { o[0] = o[1] = 0; }).steps[0], 4);
  // An even chance of ending at each step: the expected return over 3 steps is -(1 + 1/2 + 1/4).
  r = greedy_rollouts(toy_rollout({0.0, 0.5}, 3, [](const double*) { return 0.5; }), toy_model(), prefer_b);
  EXPECT_DOUBLE_EQ(r.mean_return, -1.75);
  EXPECT_EQ(r.steps[0], 3);
  EXPECT_THROW(greedy_rollouts(toy_rollout({0.0}, 3, at_half), toy_model(), prefer_b), InputError);
  EXPECT_THROW(greedy_rollouts(toy_rollout({0.0, 0.5}, 0, at_half), toy_model(), prefer_b), InputError);
  // The objective: the mapping's values, scored by the mean return.
  ModelRolloutScore score(kSpace, toy_rollout({0.0, 0.5}, 20, at_half), toy_model(), [](const IntertaskMapping& m) -> QPrior {
    const int best = m.action[0];
    return [best](const double*, double* out) { out[0] = best == 0, out[1] = best == 1; };
  });
  EXPECT_DOUBLE_EQ(score.fitness({{0, 1}, {1, 1}}), -5);
  EXPECT_DOUBLE_EQ(score.fitness({{0, 1}, {0, 1}}), -20);
}

TEST(ModelRollout, TerminationIsDeclaredForMc3dAndLearnedElsewhere) {
  EXPECT_FALSE(declared_termination(toy_task()));
  TransitionDataset d;
  d.task = toy_task();
  for (int i = 0; i < 200; ++i) {
    const double p = (i % 100) / 100.0;
    d.add({p, 0.5}, 0, 1, {p, 0.5}, p > 0.8);
  }
  const TerminationModel end = learned_termination(d, 1);
  const double low[2] = {0.1, 0.5}, high[2] = {0.97, 0.5};
  EXPECT_LT(end(low), 0.1);
  EXPECT_GT(end(high), 0.5);
  const RolloutTask task = rollout_task(d, 5, 10, 1);
  EXPECT_EQ(task.starts.size(), 10u);  // 5 starts of 2 variables
  EXPECT_DOUBLE_EQ(task.reward, 1);
}

TEST(Spearman, TiesMatchScipyOnHeldOutCases) {
  // scipy.stats.spearmanr(x, y)[0], scipy 1.10.1.
  EXPECT_NEAR(spearman({1, 2, 2, 3, 3, 3, 4}, {7, 5, 5, 4, 1, 2, 2}), -0.8574929257125442, 1e-12);
  EXPECT_NEAR(spearman({10, 20, 20, 30, 40, 40, 40, 50}, {1, 3, 2, 4, 4, 6, 5, 8}), 0.9509071946874429, 1e-12);
  EXPECT_NEAR(spearman({0.5, 0.5, 0.5, 1, 2}, {3, 1, 2, 2, 5}), 0.5735393346764044, 1e-12);
  EXPECT_NEAR(spearman({-1, -1, 2, 2, 3}, {1, 2, 1, 2, 0}), -0.5555555555555556, 1e-12);
}

TEST(SpearmanBootstrap, IsSeededHoldsRhoAndRefusesTooFewPairs) {
  const std::vector<double> x{1, 2, 3, 4, 5, 6, 7, 8, 9, 10}, y{2, 1, 4, 3, 6, 5, 8, 7, 10, 9};
  const CorrelationInterval a = spearman_bootstrap(x, y, 500, 3), b = spearman_bootstrap(x, y, 500, 3);
  EXPECT_EQ(a.low, b.low);
  EXPECT_EQ(a.high, b.high);
  EXPECT_DOUBLE_EQ(a.rho, spearman(x, y));
  EXPECT_LE(a.low, a.rho);
  EXPECT_GE(a.high, a.rho);
  EXPECT_GT(a.low, 0.5);
  const CorrelationInterval perfect = spearman_bootstrap(x, x, 200, 1);
  EXPECT_DOUBLE_EQ(perfect.high, 1.0);
  EXPECT_THROW(spearman_bootstrap({1, 2}, {1, 2}, 10, 1), InputError);
  EXPECT_THROW(spearman_bootstrap(x, y, 0, 1), InputError);
}

}  // namespace
}  // namespace game
