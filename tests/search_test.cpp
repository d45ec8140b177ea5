// The searches and their operators against toy fitnesses (no networks needed).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>

#include "hash_fitness.h"
#include "mapping/intertask_mapping.h"
#include "search/game_search.h"
#include "search/genetic_operators.h"
#include "search/master_search.h"
#include "search/rmhc_search.h"
#include "test_support.h"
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

using testing::HashFitness;

// Records every full mapping a search evaluates, in order, with its fitness. Fitness() is not
// virtual, so the recorder rebuilds each mapping from the action scores it asks for (target
// actions 0..v-1 in order, as MappingFitness::fitness does). For GAME and RMHC only: MASTER
// asks for single action scores, not full mappings.
class MappingRecorder final : public MappingFitness {
 public:
  explicit MappingRecorder(MappingFitness& inner) : inner_(inner) {}
  MappingSpace space() const override { return inner_.space(); }
  double action_score(const std::vector<int>& state, int a, int b) override {
    if (a == 0) pending_ = {state, {}};
    pending_.action.push_back(b);
    const double s = inner_.action_score(state, a, b);
    pending_sum_ = (a == 0 ? 0.0 : pending_sum_) + s;
    if (a + 1 == inner_.space().target_actions) seen.emplace_back(pending_, pending_sum_ / (a + 1));
    return s;
  }
  std::vector<std::pair<IntertaskMapping, double>> seen;  // (mapping, fitness) per FE

 private:
  MappingFitness& inner_;
  IntertaskMapping pending_;
  double pending_sum_ = 0;
};

// Constant fitness: a plateau.
class FlatFitness final : public MappingFitness {
 public:
  explicit FlatFitness(MappingSpace space) : space_(space) {}
  MappingSpace space() const override { return space_; }
  double action_score(const std::vector<int>&, int, int) override { return 0.5; }

 private:
  MappingSpace space_;
};

int hamming(const std::vector<int>& a, const std::vector<int>& b) {
  int d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d += a[i] != b[i];
  return d;
}

TEST(Master, Counts240FesForMountainCarAndFindsTheOptimum) {
  ToyFitness fitness(kMountainCar, kOptimum);
  EXPECT_EQ(MasterSearch::count(kMountainCar), 240);
  const SearchResult r = MasterSearch().run(fitness, 0, 1);
  EXPECT_EQ(r.fes, 240);
  EXPECT_EQ(r.comparisons, 240);
  EXPECT_EQ(r.best, kOptimum);
  EXPECT_DOUBLE_EQ(r.fitness, 1.0);
  EXPECT_EQ(r.trace.size(), 240u);
  // Its answer exists only once every state mapping is scored: FEs to the best are all 240.
  EXPECT_EQ(r.fes_to_best, 240);
  EXPECT_EQ(r.comparisons_to_best, 240);
  // The single action scores of the best state mapping, kept for the paper's score and the blend.
  ASSERT_EQ(r.action_scores.size(), 5u);
  for (int a = 0; a < 5; ++a) {
    ASSERT_EQ(r.action_scores[static_cast<std::size_t>(a)].size(), 3u);
    for (int b = 0; b < 3; ++b)
      EXPECT_DOUBLE_EQ(r.action_scores[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)], fitness.action_score(kOptimum.state, a, b));
  }
}

TEST(Master, RefusesKeepawayUnlessForced) {
  const MappingSpace keepaway{19, 13, 4, 3};
  // 13^19 state mappings x 4 x 3 single action mappings, exactly (13^19 alone is 1.46e21).
  long double states = 1;
  for (int j = 0; j < 19; ++j) states *= 13;
  EXPECT_DOUBLE_EQ(MasterSearch::count(keepaway), static_cast<double>(states * 12));
  EXPECT_DOUBLE_EQ(MasterSearch::count({3, 13, 4, 3}), 2197.0 * 12);  // small enough to be exact
  EXPECT_DOUBLE_EQ(MasterSearch::count({2, 3, 5, 2}), 9.0 * 10);
  ToyFitness fitness(keepaway, {std::vector<int>(19, 0), std::vector<int>(4, 0)});
  const std::string refusal = testing::message_of<InputError>([&] { MasterSearch().run(fitness, 0, 1); });
  EXPECT_NE(refusal.find("13^19"), std::string::npos) << refusal;
}

TEST(Game, FindsTheToyOptimumAndIsReproducible) {
  ToyFitness fitness(kMountainCar, kOptimum);
  const GameSearch search(GameSettings{});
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

TEST(Operators, OnePointIsAPrefixAndASuffixWithAUniformCut) {
  Rng rng(11);
  const IntertaskMapping a{{0, 0, 0, 0}, {0, 0, 0, 0, 0}}, b{{1, 1, 1, 1}, {2, 2, 2, 2, 2}};
  std::vector<int> cuts(5, 0);
  const int trials = 8000;
  for (int i = 0; i < trials; ++i) {
    auto [c1, c2] = one_point_crossover(a, b, Chromosome::Action, rng);
    // Child 1 is parent 1 before the cut and parent 2 after: 0...0 2...2; child 2 the reverse.
    const auto cut = static_cast<std::size_t>(std::count(c1.action.begin(), c1.action.end(), 0));
    ASSERT_GE(cut, 1u);
    ASSERT_LE(cut, 4u);
    for (std::size_t g = 0; g < 5; ++g) {
      ASSERT_EQ(c1.action[g], g < cut ? 0 : 2) << "not a prefix/suffix at cut " << cut;
      ASSERT_EQ(c2.action[g], g < cut ? 2 : 0);
    }
    ++cuts[cut];
  }
  // The cut after position 1..4 is uniform: 2000 each expected, standard deviation 39.
  for (int c = 1; c <= 4; ++c) EXPECT_NEAR(cuts[static_cast<std::size_t>(c)] / static_cast<double>(trials), 0.25, 0.025) << "cut " << c;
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
  long changed_genes = 0, changed_actions = 0;
  for (int i = 0; i < 5000; ++i) {
    IntertaskMapping m{{0, 0, 0, 0}, {0, 0, 0, 0, 0}};
    uniform_mutation(m, 0.3, kMountainCar, rng);
    for (int g : m.state) changed_genes += g != 0;
    for (int g : m.action) changed_actions += g != 0;
  }
  // A state gene changes with probability 0.3 * (1 - 1/2) = 0.15.
  EXPECT_NEAR(static_cast<double>(changed_genes) / 20000.0, 0.15, 0.01);
  // An action gene with probability 0.3 * (1 - 1/3) = 0.2 (25000 genes: standard error 0.0025).
  EXPECT_NEAR(static_cast<double>(changed_actions) / 25000.0, 0.2, 0.01);
  long comparisons = 0;
  std::vector<int> wins(4, 0);
  for (int i = 0; i < 4000; ++i) ++wins[tournament({0.1, 0.4, 0.3, 0.2}, 2, rng, comparisons)];
  EXPECT_EQ(comparisons, 4000);
  // With k = 2 drawn with replacement, the best (index 1) wins with probability 1 - (3/4)^2.
  EXPECT_NEAR(wins[1] / 4000.0, 1 - 0.5625, 0.03);
  EXPECT_NEAR(wins[0] / 4000.0, 1.0 / 16, 0.02);  // the worst wins only when drawn twice
}

// Comparator calls std::stable_sort makes on n equal scores (the elitist sort GAME counts).
long stable_sort_comparisons(std::size_t n) {
  std::vector<double> scores(n, 0.5);
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  long calls = 0;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    ++calls;
    return scores[a] > scores[b];
  });
  return calls;
}

// One source variable and one source action: every mapping is the same, so the parents never
// differ and every draw's count is fixed. Worked out per generation of the GAME rules:
// the elitist sort, a tournament of k for the first parent (k - 1 comparisons), 10 redraws of
// the second (each a tournament and a distinct-parent check), the crossover, one per child
// mutated.
TEST(Game, CountsOfTwoGenerationsWorkedOutByHand) {
  const MappingSpace single{4, 1, 5, 1};
  FlatFitness flat(single);
  {
    // Fusion, pop 2, no elite, k 3: two pairs (one child each) per generation.
    const SearchResult r = GameSearch({2, 1.0, 0.5, CrossoverKind::Fusion, 3, 0}).run(flat, 6, 1);
    const long per_child = 2 + 10 * (2 + 1) + 1 + 1;  // 34
    EXPECT_EQ(r.fes, 6);
    EXPECT_EQ(r.comparisons, 2 * (stable_sort_comparisons(2) + 2 * per_child));
    ASSERT_EQ(r.generations.size(), 2u);
    EXPECT_EQ(r.generations[0].first, 4);
    EXPECT_EQ(r.generations[1].first, 6);
    EXPECT_EQ(r.fes_to_best, 1);  // a plateau: the first mapping stays the best
    EXPECT_EQ(r.comparisons_to_best, 0);
  }
  {
    // One-point, pop 3, top-1, k 2: one pair gives both children.
    const SearchResult r = GameSearch({3, 1.0, 0.5, CrossoverKind::OnePoint, 2, 1}).run(flat, 7, 1);
    EXPECT_EQ(r.fes, 7);
    EXPECT_EQ(r.comparisons, 2 * (stable_sort_comparisons(3) + 1 + 10 * (1 + 1) + 1 + 2));
    ASSERT_EQ(r.generations.size(), 2u);
    EXPECT_EQ(r.generations[0].first, 5);  // the elite is kept, not evaluated again
    EXPECT_EQ(r.generations[1].first, 7);
  }
  {
    // No crossover: the parents are copied, no crossover comparison.
    const SearchResult r = GameSearch({3, 0.0, 0.5, CrossoverKind::Fusion, 2, 1}).run(flat, 7, 1);
    EXPECT_EQ(r.comparisons, 2 * (stable_sort_comparisons(3) + 1 + 10 * (1 + 1) + 2));
  }
}

// The paper's Mountain Car settings: 10 FEs of initial population, then 9 children per
// generation (top-1 survives unevaluated), the last generation cut at the budget; the trace
// is the best fitness so far after every FE and the reported best is the first mapping that
// reached it.
TEST(Game, GenerationsTraceAndBestFollowTheEvaluations) {
  HashFitness hash(kMountainCar);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    MappingRecorder recorder(hash);
    const SearchResult r = GameSearch(GameSettings{}).run(recorder, 240, seed);
    ASSERT_EQ(recorder.seen.size(), 240u);
    ASSERT_EQ(r.generations.size(), 26u);  // 10 + 25 x 9 = 235, then 5 of a 26th
    for (std::size_t g = 0; g < 25; ++g) EXPECT_EQ(r.generations[g].first, static_cast<long>(10 + 9 * (g + 1)));
    EXPECT_EQ(r.generations.back().first, 240);
    double best = -1;
    long at = 0;
    for (std::size_t i = 0; i < 240; ++i) {
      if (recorder.seen[i].second > best) {
        best = recorder.seen[i].second;
        at = static_cast<long>(i) + 1;
      }
      ASSERT_DOUBLE_EQ(r.trace[i], best) << "FE " << i + 1;
    }
    EXPECT_DOUBLE_EQ(r.fitness, best);
    EXPECT_EQ(r.fes_to_best, at);
    EXPECT_EQ(r.best, recorder.seen[static_cast<std::size_t>(at - 1)].first);
    EXPECT_LT(r.comparisons_to_best, r.comparisons);
    // The best of each generation never falls with top-1 elitism, and it is the best of the
    // children evaluated in it or the elite.
    for (std::size_t g = 1; g < r.generations.size(); ++g) EXPECT_GE(r.generations[g].second, r.generations[g - 1].second);
  }
}

// With crossover always and mutation off, every child of the first generation is a fusion of
// two different mappings of the initial population: the crossed chromosome takes each gene from
// one of them, the other chromosome is the fitter parent's. Some children must be new mappings
// (crossover happened), and some must not be a one-point child (a prefix of one parent and a
// suffix of the other).
bool fusion_child_of(const IntertaskMapping& c, const std::vector<std::pair<IntertaskMapping, double>>& parents) {
  for (std::size_t i = 0; i < parents.size(); ++i)
    for (std::size_t j = 0; j < parents.size(); ++j) {
      const auto& [p1, f1] = parents[i];
      const auto& [p2, f2] = parents[j];
      if (i == j || p1 == p2 || f1 < f2) continue;  // p1 is the fitter
      auto genes_from = [](const std::vector<int>& x, const std::vector<int>& a, const std::vector<int>& b) {
        for (std::size_t g = 0; g < x.size(); ++g)
          if (x[g] != a[g] && x[g] != b[g]) return false;
        return true;
      };
      if (c.action == p1.action && genes_from(c.state, p1.state, p2.state)) return true;
      if (c.state == p1.state && genes_from(c.action, p1.action, p2.action)) return true;
    }
  return false;
}

bool one_point_child_of(const IntertaskMapping& c, const std::vector<std::pair<IntertaskMapping, double>>& parents) {
  auto split = [](const std::vector<int>& x, const std::vector<int>& a, const std::vector<int>& b) {
    for (std::size_t cut = 1; cut < x.size(); ++cut) {
      bool ok = true;
      for (std::size_t g = 0; g < x.size() && ok; ++g) ok = x[g] == (g < cut ? a[g] : b[g]);
      if (ok) return true;
    }
    return false;
  };
  for (const auto& [p1, f1] : parents)
    for (const auto& [p2, f2] : parents) {
      if (c.action == p1.action && split(c.state, p1.state, p2.state)) return true;
      if (c.state == p1.state && split(c.action, p1.action, p2.action)) return true;
    }
  return false;
}

TEST(Game, ChildrenAreFusionsOfTwoDifferentParents) {
  const MappingSpace wide{8, 3, 8, 3};  // long chromosomes: parents differ in many genes
  HashFitness hash(wide);
  int new_children = 0, not_one_point = 0, copies_without_crossover = 0, children = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    MappingRecorder recorder(hash);
    GameSearch({6, 1.0, 0.0, CrossoverKind::Fusion, 2, 1}).run(recorder, 11, seed);
    ASSERT_EQ(recorder.seen.size(), 11u);
    const std::vector<std::pair<IntertaskMapping, double>> parents(recorder.seen.begin(), recorder.seen.begin() + 6);
    for (std::size_t i = 6; i < 11; ++i) {
      const IntertaskMapping& child = recorder.seen[i].first;
      ++children;
      EXPECT_TRUE(fusion_child_of(child, parents)) << "seed " << seed << " child " << child.id();
      new_children += std::none_of(parents.begin(), parents.end(), [&](const auto& p) { return p.first == child; });
      not_one_point += !one_point_child_of(child, parents);
    }
    // Control: without crossover every child is a copy of a parent.
    MappingRecorder copies(hash);
    GameSearch({6, 0.0, 0.0, CrossoverKind::Fusion, 2, 1}).run(copies, 11, seed);
    for (std::size_t i = 6; i < 11; ++i)
      copies_without_crossover +=
          std::any_of(copies.seen.begin(), copies.seen.begin() + 6, [&](const auto& p) { return p.first == copies.seen[i].first; });
  }
  EXPECT_EQ(copies_without_crossover, 50);
  // Measured on these 10 seeds: of 50 children, 48 new and 43 not explainable by one cut.
  EXPECT_GE(new_children, 25);
  EXPECT_GE(not_one_point, 20);
  (void)children;
}

// A constant fitness: RMHC's child never strictly beats its parent, so the parent stays the
// first mapping and every child is it with at most one state and one action gene redrawn.
// Accepting equal children would make the parent wander.
TEST(Rmhc, StaysOnThePlateauItStartedFrom) {
  FlatFitness flat(kMountainCar);
  MappingRecorder recorder(flat);
  const SearchResult r = RmhcSearch().run(recorder, 240, 3);
  ASSERT_EQ(recorder.seen.size(), 240u);
  const IntertaskMapping& start = recorder.seen.front().first;
  int moved_state = 0, moved_action = 0;
  for (std::size_t i = 1; i < recorder.seen.size(); ++i) {
    const IntertaskMapping& child = recorder.seen[i].first;
    ASSERT_LE(hamming(child.state, start.state), 1) << "FE " << i + 1 << ": the parent moved on a plateau";
    ASSERT_LE(hamming(child.action, start.action), 1) << "FE " << i + 1;
    moved_state += hamming(child.state, start.state);
    moved_action += hamming(child.action, start.action);
  }
  // Each step redraws one gene of each chromosome: it changes a state gene with probability
  // 1/2 and an action gene with 2/3 (239 steps: about 120 and 159).
  EXPECT_GT(moved_state, 80);
  EXPECT_GT(moved_action, 120);
  EXPECT_EQ(r.best, start);
  EXPECT_EQ(r.fes_to_best, 1);
  EXPECT_EQ(r.comparisons_to_best, 0);
}

// With distinct fitnesses, replaying the evaluations: each child is the current parent with at
// most one gene of each chromosome changed, and it becomes the parent exactly when strictly fitter.
TEST(Rmhc, ReplacesTheParentOnlyWithAStrictlyFitterChild) {
  HashFitness hash(kMountainCar);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    MappingRecorder recorder(hash);
    const SearchResult r = RmhcSearch().run(recorder, 240, seed);
    auto [parent, parent_fitness] = recorder.seen.front();
    int accepted = 0;
    for (std::size_t i = 1; i < recorder.seen.size(); ++i) {
      const auto& [child, f] = recorder.seen[i];
      ASSERT_LE(hamming(child.state, parent.state), 1);
      ASSERT_LE(hamming(child.action, parent.action), 1);
      if (f > parent_fitness) {
        parent = child;
        parent_fitness = f;
        ++accepted;
      }
    }
    EXPECT_GT(accepted, 2);
    EXPECT_EQ(r.best, parent);
    EXPECT_DOUBLE_EQ(r.fitness, parent_fitness);
  }
}

// A non-separable toy with one target variable and two source variables. State mapping {0}
// scores 0.7 everywhere except 0.75 where the source action differs from the target action
// (mean 0.725, assembled fitness 0.75); {1} scores 0.95 on the diagonal and 0.2 off it (mean
// 0.575, assembled fitness 0.95). MASTER chooses by the mean: {0}, with each target action's
// best single score: {1, 0}.
class NonSeparable final : public MappingFitness {
 public:
  MappingSpace space() const override { return {1, 2, 2, 2}; }
  double action_score(const std::vector<int>& state, int a, int b) override {
    if (state[0] == 0) return b != a ? 0.75 : 0.7;
    return b == a ? 0.95 : 0.2;
  }
};

TEST(Master, ChoosesByTheMeanSingleActionScore) {
  NonSeparable toy;
  const SearchResult r = MasterSearch().run(toy, 0, 1);
  EXPECT_EQ(r.fes, 8);  // 2^1 x 2 x 2
  EXPECT_EQ(r.comparisons, 8);
  EXPECT_EQ(r.best, (IntertaskMapping{{0}, {1, 0}}));
  EXPECT_DOUBLE_EQ(r.fitness, 0.75);  // the assembled mapping's fitness, not the mean 0.725
  ASSERT_EQ(r.action_scores.size(), 2u);
  EXPECT_DOUBLE_EQ(r.action_scores[0][0], 0.7);
  EXPECT_DOUBLE_EQ(r.action_scores[0][1], 0.75);
  EXPECT_DOUBLE_EQ(r.action_scores[1][0], 0.75);
  EXPECT_EQ(r.fes_to_best, 8);
  // GAME, which maximises the assembled fitness, finds the other state mapping.
  const SearchResult g = GameSearch({4, 0.8, 0.3, CrossoverKind::Fusion, 2, 1}).run(toy, 60, 1);
  EXPECT_EQ(g.best, (IntertaskMapping{{1}, {0, 1}}));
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
  const TaskSpec target{
      "mc3d", {{"x", -1.2, 0.6}, {"x_dot", -0.07, 0.07}, {"y", -1.2, 0.6}, {"y_dot", -0.07, 0.07}}, {"Neutral", "West", "East", "South", "North"}};
  const IntertaskMapping hand = hand_coded_mapping(source, target);
  EXPECT_EQ(hand.id(), "0,1,0,1|1,0,2,0,2");
  EXPECT_EQ(parse_mapping("0,1,0,1|1,0,2,0,2", source, target), hand);
  EXPECT_EQ(describe(hand, source, target),
            "{x->x, x_dot->x_dot, y->x, y_dot->x_dot | Neutral->Neutral, West->Left, East->Right, South->Left, North->Right}");
  auto error = [&](const std::string& text) { return testing::message_of<InputError>([&] { parse_mapping(text, source, target); }); };
  EXPECT_NE(error("0,1,0|1,0,2,0,2").find("3 state genes given, the target task has 4"), std::string::npos);
  EXPECT_NE(error("0,1,0,2|1,0,2,0,2").find("state gene 3 = 2 is out of range 0..1"), std::string::npos);
  EXPECT_NE(error("0,1,0,1|1,0,2,0,3").find("action gene 4 = 3 is out of range 0..2"), std::string::npos);
  EXPECT_NE(error("0,1,0,1").find("must be \"state genes|action genes\""), std::string::npos);
  EXPECT_NE(error("0,1,0,z|1,0,2,0,2").find("'z' is neither"), std::string::npos);
  EXPECT_THROW(hand_coded_mapping(target, source), InputError);
}

}  // namespace
}  // namespace game
