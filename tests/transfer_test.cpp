#include <gtest/gtest.h>

#include <cmath>

#include "envs/registry.h"
#include "rl/episode_runner.h"
#include "rl/learning_defaults.h"
#include "test_support.h"
#include "transfer/blended_q_value_reuse.h"
#include "transfer/q_value_reuse.h"
#include "transfer/target_learning.h"
#include "util/errors.h"

namespace game {
namespace {

struct Tasks {
  std::unique_ptr<Environment> source = make_environment("mc2d");
  std::unique_ptr<Environment> target = make_environment("mc3d");
};

std::shared_ptr<SarsaLambda> trained_source(Environment& env, int episodes) {
  std::shared_ptr<SarsaLambda> agent = testing::agent_from_defaults(env.spec(), 1);
  train_agent(env, *agent, episodes, 2);
  return agent;
}

TEST(QValueReuse, EqualsTheFormulaForTheHandCodedMapping) {
  Tasks t;
  auto source = trained_source(*t.source, 20);
  const IntertaskMapping hand = hand_coded_mapping(t.source->spec(), t.target->spec());
  const QValueReuse reuse(source, t.source->spec(), t.target->spec(), hand);
  EXPECT_EQ(reuse.copies(), 2);
  for (const std::vector<double>& s : {std::vector<double>{0.1, 0.5, 0.7, 0.4}, std::vector<double>{0.9, 0.2, 0.3, 0.8}}) {
    double out[5];
    reuse(s.data(), out);
    const double xs[2] = {s[0], s[1]}, ys[2] = {s[2], s[3]};
    // Q(s, a) = Q_src(x, x_dot, action[a]) + Q_src(y, y_dot, action[a]); action = N, L, R, L, R.
    const int action[5] = {1, 0, 2, 0, 2};
    for (int a = 0; a < 5; ++a) EXPECT_DOUBLE_EQ(out[a], source->q_value(xs, action[a]) + source->q_value(ys, action[a]));
  }
}

TEST(QValueReuse, UnmappedSourceVariablesTakeTheMiddle) {
  Tasks t;
  auto source = trained_source(*t.source, 5);
  const IntertaskMapping all_x{{0, 0, 0, 0}, {0, 1, 2, 0, 1}};  // nothing maps to x_dot
  const QValueReuse reuse(source, t.source->spec(), t.target->spec(), all_x);
  EXPECT_EQ(reuse.copies(), 4);
  const double s[4] = {0.1, 0.2, 0.3, 0.4};
  for (int k = 0; k < 4; ++k) {
    const auto state = reuse.source_state(s, k);
    EXPECT_DOUBLE_EQ(state[0], s[k]);
    EXPECT_DOUBLE_EQ(state[1], 0.5);
  }
  EXPECT_THROW(QValueReuse(source, t.source->spec(), t.target->spec(), {{0, 1}, {0}}), InputError);
}

TEST(BlendedQValueReuse, WeightsAreInverseMsesNormalisedPerTargetAction) {
  // Scores 0.9, 0.8, 0.6: MSEs 0.1, 0.2, 0.4, inverse 10, 5, 2.5, total 17.5.
  const auto w = inverse_mse_weights({{0.9, 0.8, 0.6}, {0.5, 0.5, 0.5}, {1.0, 0.7, 1.0}});
  EXPECT_NEAR(w[0][0], 10 / 17.5, 1e-15);
  EXPECT_NEAR(w[0][1], 5 / 17.5, 1e-15);
  EXPECT_NEAR(w[0][2], 2.5 / 17.5, 1e-15);
  for (double x : w[1]) EXPECT_NEAR(x, 1.0 / 3, 1e-15);
  EXPECT_EQ(w[2], (std::vector<double>{0.5, 0.0, 0.5}));  // MSE 0: the limit of 1/MSE
  EXPECT_THROW(inverse_mse_weights({{0.5, 1.2, 0.1}}), InputError);
  EXPECT_THROW(inverse_mse_weights({{0.5, 0.5}, {0.5}}), InputError);
}

TEST(BlendedQValueReuse, EqualsTheHandComputationOnAConstructedCase) {
  Tasks t;
  auto source = trained_source(*t.source, 20);
  // MASTER-like scores for the 5 target actions over the 3 source actions, and the hand-coded
  // state genes (x, y -> x; x_dot, y_dot -> x_dot).
  const std::vector<std::vector<double>> scores{{0.99, 0.98, 0.97}, {0.999, 0.99, 0.9}, {0.9, 0.99, 0.999}, {0.95, 0.95, 0.95}, {0.8, 0.6, 0.99}};
  const std::vector<int> state{0, 1, 0, 1};
  const BlendedQValueReuse blend(source, t.source->spec(), t.target->spec(), state, inverse_mse_weights(scores));
  for (const std::vector<double>& s : {std::vector<double>{0.1, 0.5, 0.7, 0.4}, std::vector<double>{0.9, 0.2, 0.3, 0.8}}) {
    double out[5];
    blend(s.data(), out);
    const double xs[2] = {s[0], s[1]}, ys[2] = {s[2], s[3]};
    for (int a = 0; a < 5; ++a) {
      // By hand: w_ab = (1 / (1 - score_ab)) / sum_b' 1 / (1 - score_ab'), and
      // Q(s, a) = sum_b w_ab (Q_src(x, x_dot, b) + Q_src(y, y_dot, b)).
      double inverse[3], total = 0;
      for (int b = 0; b < 3; ++b) total += inverse[b] = 1 / (1 - scores[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)]);
      double expected = 0;
      for (int b = 0; b < 3; ++b) expected += inverse[b] / total * (source->q_value(xs, b) + source->q_value(ys, b));
      EXPECT_NEAR(out[a], expected, 1e-9 * (1 + std::abs(expected)));
    }
  }
  // One source action with all the weight is plain Q-value reuse with that action gene.
  const std::vector<std::vector<double>> one_hot{{0, 1, 0}, {1, 0, 0}, {0, 0, 1}, {1, 0, 0}, {0, 0, 1}};
  const BlendedQValueReuse picked(source, t.source->spec(), t.target->spec(), state, one_hot);
  const QValueReuse reuse(source, t.source->spec(), t.target->spec(), {state, {1, 0, 2, 0, 2}});
  const double s[4] = {0.3, 0.6, 0.2, 0.5};
  double a[5], b[5];
  picked(s, a);
  reuse(s, b);
  for (int i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(a[i], b[i]);
  EXPECT_THROW(BlendedQValueReuse(source, t.source->spec(), t.target->spec(), state, {{1, 0, 0}}), InputError);
}

TEST(QValueReuse, PriorEntersActionValuesAndLearningStartsFromIt) {
  const auto coder = std::shared_ptr<const TileCoder>(make_tile_coder({TileCodingSpec::Layout::Joint, 2, {4, 4}, 0}));
  SarsaLambda agent(coder, 3, {0.5, 0.0, 1.0, 0.0, 0.01}, 1);
  agent.set_prior([](const double*, double* out) {
    out[0] = -5;
    out[1] = 2;
    out[2] = -1;
  });
  const double s[2] = {0.3, 0.3};
  EXPECT_DOUBLE_EQ(agent.q_value(s, 1), 2);
  EXPECT_EQ(agent.choose_action(s), 1);  // the prior decides while the weights are zero
  agent.begin_episode(s);
  agent.end_episode(0.0);  // delta = 0 - (0 + 2)
  EXPECT_DOUBLE_EQ(agent.q_value(s, 1), 2 + 0.5 * (0 - 2));
}

TEST(Transfer, HandCodedMappingBeatsNoTransferEarly) {
  Tasks t;
  auto source = trained_source(*t.source, 100);
  const auto reuse = std::make_shared<const QValueReuse>(source, t.source->spec(), t.target->spec(),
                                                         hand_coded_mapping(t.source->spec(), t.target->spec()));
  const auto d = learning_defaults(t.target->spec());
  const TargetLearningSpec spec{d.tile_coding, d.sarsa, 1000, 10, 10, 10};
  const PriorStart start(QValueReuse::as_prior(reuse));
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    long with = 0, without = 0;
    for (int s : learn_target(*t.target, spec, &start, seed).steps) with += s;
    for (int s : learn_target(*t.target, spec, nullptr, seed).steps) without += s;
    // Steps over the first 10 episodes, no transfer over hand-coded transfer: measured
    // 13.8-18.9x over 3 source agents x target seeds 1-10 (about 2,500 steps against 42,000);
    // 8x is well inside it, and a prior that did nothing would give about 1x.
    EXPECT_GT(without, 8 * with) << "seed " << seed << ": " << with << " steps with transfer, " << without << " without";
  }
}

TEST(TargetLearning, StopsAtTheThresholdAfterTheMinimum) {
  Tasks t;
  const auto d = learning_defaults(t.target->spec());
  const TargetLearningResult r = learn_target(*t.target, {d.tile_coding, d.sarsa, 1000, 10, 60, 300}, nullptr, 3);
  ASSERT_TRUE(r.episodes_to_threshold.has_value());
  EXPECT_EQ(r.steps.size(), static_cast<std::size_t>(std::max(60, *r.episodes_to_threshold)));
  long before = 0;
  for (int i = 0; i < *r.episodes_to_threshold; ++i) before += r.steps[static_cast<std::size_t>(i)];
  EXPECT_EQ(r.steps_to_threshold, before);
}

}  // namespace
}  // namespace game
