// The searches and their operators against toy fitnesses (no networks needed).

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "mapping/intertask_mapping.h"
#include "search/game_search.h"
#include "search/genetic_operators.h"
#include "search/master_search.h"
#include "search/rmhc_search.h"
#include "util/errors.h"

namespace game {
namespace {

// Fitness is high when genes match a hidden optimum: each target action's score grows with
// the matching state genes and is highest for its optimal source action.
class ToyFitness final : public MappingFitness {
 public:
  ToyFitness(MappingSpace space, IntertaskMapping optimum) : space_(space), optimum_(std::move(optimum)) {}
  MappingSpace space() const override { return space_; }
  double action_score(const std::vector<int>& state, int a, int b) override {
    int matching = 0;
    for (std::size_t j = 0; j < state.size(); ++j) matching += state[j] == optimum_.state[j];
    const double state_part = static_cast<double>(matching) / static_cast<double>(state.size());
    return 0.5 + 0.3 * state_part + (b == optimum_.action[static_cast<std::size_t>(a)] ? 0.2 : 0.05 * b / space_.source_actions);
  }

 private:
  MappingSpace space_;
  IntertaskMapping optimum_;
};

const MappingSpace kMountainCar{4, 2, 5, 3};
const IntertaskMapping kOptimum{{0, 1, 0, 1}, {1, 0, 2, 0, 2}};

TEST(Master, Counts240FesForMountainCarAndFindsTheOptimum) {
  ToyFitness fitness(kMountainCar, kOptimum);
  EXPECT_EQ(MasterSearch::count(kMountainCar), 240);
  const SearchResult r = MasterSearch().run(fitness, 0, 1);
  EXPECT_EQ(r.fes, 240);
  EXPECT_EQ(r.comparisons, 240);
  EXPECT_EQ(r.best, kOptimum);
  EXPECT_DOUBLE_EQ(r.fitness, 1.0);
  EXPECT_EQ(r.trace.size(), 240u);
  // The single action scores of the best state mapping, kept for the paper's score and the blend.
  ASSERT_EQ(r.action_scores.size(), 5u);
  for (int a = 0; a < 5; ++a) {
    ASSERT_EQ(r.action_scores[static_cast<std::size_t>(a)].size(), 3u);
    for (int b = 0; b < 3; ++b) EXPECT_DOUBLE_EQ(r.action_scores[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)], fitness.action_score(kOptimum.state, a, b));
  }
}

TEST(Master, RefusesKeepawayUnlessForced) {
  const MappingSpace keepaway{19, 13, 4, 3};
  EXPECT_GT(MasterSearch::count(keepaway), 1e21);
  ToyFitness fitness(keepaway, {std::vector<int>(19, 0), std::vector<int>(4, 0)});
  try {
    MasterSearch().run(fitness, 0, 1);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("13^19"), std::string::npos) << e.what();
  }
}

TEST(Game, FindsTheToyOptimumAndIsReproducible) {
  ToyFitness fitness(kMountainCar, kOptimum);
  const GameSearch search(GameSettings::mountain_car());
  int found = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const SearchResult r = search.run(fitness, 240, seed);
    EXPECT_EQ(r.fes, 240);
    EXPECT_EQ(r.trace.size(), 240u);
    EXPECT_LE(r.fes_to_best, 240);
    EXPECT_LE(r.comparisons_to_best, r.comparisons);
    for (std::size_t i = 1; i < r.trace.size(); ++i) EXPECT_GE(r.trace[i], r.trace[i - 1]);  // the best never gets worse
    found += r.best == kOptimum;
  }
  EXPECT_GE(found, 8);
  const SearchResult a = search.run(fitness, 240, 5), b = search.run(fitness, 240, 5);
  EXPECT_EQ(a.best, b.best);
  EXPECT_EQ(a.trace, b.trace);
  EXPECT_EQ(a.comparisons, b.comparisons);
}

TEST(Game, ElitismKeepsTheBestInEveryGeneration) {
  ToyFitness toy(kMountainCar, kOptimum);
  bool dropped_without_elite = false;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    // Heavy mutation makes children worse than their parents most of the time.
    const SearchResult kept = GameSearch({10, 0.8, 0.6, CrossoverKind::OnePoint, 2, 1}).run(toy, 400, seed);
    ASSERT_GT(kept.generations.size(), 10u);
    for (std::size_t g = 1; g < kept.generations.size(); ++g) EXPECT_GE(kept.generations[g].second, kept.generations[g - 1].second);
    const SearchResult lost = GameSearch({10, 0.8, 0.6, CrossoverKind::OnePoint, 2, 0}).run(toy, 400, seed);
    for (std::size_t g = 1; g < lost.generations.size(); ++g) dropped_without_elite |= lost.generations[g].second < lost.generations[g - 1].second;
  }
  EXPECT_TRUE(dropped_without_elite);  // the check above can fail: without elites the best is lost
}

TEST(Rmhc, NeverAcceptsAWorseOrEqualChildAndClimbs) {
  ToyFitness fitness(kMountainCar, kOptimum);
  const SearchResult r = RmhcSearch().run(fitness, 240, 7);
  EXPECT_EQ(r.fes, 240);
  EXPECT_EQ(r.comparisons, 2 * 239);
  EXPECT_EQ(r.comparisons_to_best, 2 * (r.fes_to_best - 1));
  for (std::size_t i = 1; i < r.trace.size(); ++i) EXPECT_GE(r.trace[i], r.trace[i - 1]);
  EXPECT_EQ(r.best, kOptimum);
}

TEST(Operators, OnePointNeverMixesChromosomes) {
  Rng rng(1);
  const IntertaskMapping a{{0, 0, 0, 0}, {0, 0, 0, 0, 0}}, b{{1, 1, 1, 1}, {2, 2, 2, 2, 2}};
  for (int i = 0; i < 200; ++i) {
    auto [c1, c2] = one_point_crossover(a, b, Chromosome::State, rng);
    EXPECT_EQ(c1.action, a.action);  // the action chromosome is untouched
    EXPECT_EQ(c2.action, b.action);
    EXPECT_EQ(c1.state.front(), 0);  // the cut is after position 1..3
    EXPECT_EQ(c1.state.back(), 1);
    for (int j = 0; j < 4; ++j) EXPECT_EQ(c1.state[j] + c2.state[j], 1);
    auto [d1, d2] = one_point_crossover(a, b, Chromosome::Action, rng);
    EXPECT_EQ(d1.state, a.state);
    EXPECT_EQ(d2.state, b.state);
    EXPECT_EQ(d1.action.front(), 0);
    EXPECT_EQ(d1.action.back(), 2);
  }
}

TEST(Operators, FusionCopiesAgreementAndLeansToTheFitterParent) {
  Rng rng(2);
  const IntertaskMapping a{{0, 1, 0, 1}, {0, 1, 2, 0, 1}}, b{{1, 1, 1, 1}, {0, 2, 2, 1, 0}};
  long from_a = 0, differing = 0;
  const int trials = 20000;
  for (int i = 0; i < trials; ++i) {
    const IntertaskMapping child = fusion_crossover(a, 3.0, b, 1.0, Chromosome::Action, rng);
    EXPECT_EQ(child.state, a.state);  // the other chromosome comes from the fitter parent
    EXPECT_EQ(child.action[0], 0);    // agreeing genes are copied
    EXPECT_EQ(child.action[2], 2);
    for (int g : {1, 3, 4}) {
      ++differing;
      from_a += child.action[static_cast<std::size_t>(g)] == a.action[static_cast<std::size_t>(g)];
    }
  }
  // P(parent 1's gene) = 3 / (3 + 1) = 0.75; 60000 draws: standard error 0.0018.
  EXPECT_NEAR(static_cast<double>(from_a) / static_cast<double>(differing), 0.75, 0.01);
}

TEST(Operators, MutationRateAndTournament) {
  Rng rng(3);
  long changed_genes = 0;
  for (int i = 0; i < 5000; ++i) {
    IntertaskMapping m{{0, 0, 0, 0}, {0, 0, 0, 0, 0}};
    uniform_mutation(m, 0.3, kMountainCar, rng);
    for (int g : m.state) changed_genes += g != 0;
  }
  // A state gene changes with probability 0.3 * (1 - 1/2) = 0.15.
  EXPECT_NEAR(static_cast<double>(changed_genes) / 20000.0, 0.15, 0.01);
  long comparisons = 0;
  std::vector<int> wins(4, 0);
  for (int i = 0; i < 4000; ++i) ++wins[tournament({0.1, 0.4, 0.3, 0.2}, 2, rng, comparisons)];
  EXPECT_EQ(comparisons, 4000);
  // With k = 2 drawn with replacement, the best (index 1) wins with probability 1 - (3/4)^2.
  EXPECT_NEAR(wins[1] / 4000.0, 1 - 0.5625, 0.03);
  EXPECT_NEAR(wins[0] / 4000.0, 1.0 / 16, 0.02);  // the worst wins only when drawn twice
}

TEST(Settings, AreValidated) {
  EXPECT_THROW(GameSearch({1, 0.8, 0.1, CrossoverKind::Fusion, 4, 0}), InputError);
  EXPECT_THROW(GameSearch({10, 1.5, 0.1, CrossoverKind::Fusion, 4, 1}), InputError);
  EXPECT_THROW(GameSearch({10, 0.8, 0.1, CrossoverKind::Fusion, 0, 1}), InputError);
  EXPECT_THROW(GameSearch({10, 0.8, 0.1, CrossoverKind::Fusion, 4, 10}), InputError);
  EXPECT_THROW(parse_crossover("two-point"), InputError);
}

TEST(Mapping, ParsesValidatesAndNames) {
  const TaskSpec source{"mc2d", {{"x", -1.2, 0.6}, {"x_dot", -0.07, 0.07}}, {"Left", "Neutral", "Right"}};
  const TaskSpec target{"mc3d", {{"x", -1.2, 0.6}, {"x_dot", -0.07, 0.07}, {"y", -1.2, 0.6}, {"y_dot", -0.07, 0.07}},
                        {"Neutral", "West", "East", "South", "North"}};
  const IntertaskMapping hand = hand_coded_mountain_car_mapping(source, target);
  EXPECT_EQ(hand.id(), "0,1,0,1|1,0,2,0,2");
  EXPECT_EQ(parse_mapping("0,1,0,1|1,0,2,0,2", source, target), hand);
  EXPECT_EQ(describe(hand, source, target), "{x->x, x_dot->x_dot, y->x, y_dot->x_dot | Neutral->Neutral, West->Left, East->Right, South->Left, North->Right}");
  auto error = [&](const std::string& text) {
    try {
      parse_mapping(text, source, target);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("0,1,0|1,0,2,0,2").find("3 state genes given, the target task has 4"), std::string::npos);
  EXPECT_NE(error("0,1,0,2|1,0,2,0,2").find("state gene 3 = 2 is out of range 0..1"), std::string::npos);
  EXPECT_NE(error("0,1,0,1|1,0,2,0,3").find("action gene 4 = 3 is out of range 0..2"), std::string::npos);
  EXPECT_NE(error("0,1,0,1").find("must be \"state genes|action genes\""), std::string::npos);
  EXPECT_NE(error("0,1,0,z|1,0,2,0,2").find("'z' is neither"), std::string::npos);
  EXPECT_THROW(hand_coded_mountain_car_mapping(target, source), InputError);
}

}  // namespace
}  // namespace game
