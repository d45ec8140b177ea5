// Searches beyond GAME (issue 12): exact action genes for every state mapping, and MAP-Elites
// over mappings, on toy fitnesses and on a small real Mountain Car fitness.

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <tuple>

#include <nlohmann/json.hpp>

#include "data/collect.h"
#include "envs/registry.h"
#include "fitness/mapped_fitness.h"
#include "cli_in_process.h"
#include "hash_fitness.h"
#include "models/transition_trainer.h"
#include "search/exact_actions_search.h"
#include "search/game_search.h"
#include "search/genetic_operators.h"
#include "search/map_elites_search.h"
#include "search/master_search.h"
#include "search/searcher_factory.h"
#include "small_mountain_car_problem.h"
#include "test_support.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/random.h"

namespace game {
namespace {

const MappingSpace kMountainCar{4, 2, 5, 3};

// As in search_test: the score grows with the state genes that match a hidden optimum and is
// highest for the optimum's source action. Counts the scores asked for, per (state, a, b).
class ToyFitness final : public MappingFitness {
 public:
  ToyFitness(MappingSpace space, IntertaskMapping optimum) : space_(space), optimum_(std::move(optimum)) {}
  MappingSpace space() const override { return space_; }
  double action_score(const std::vector<int>& state, int a, int b) override {
    ++asked[{IntertaskMapping{state, {}}.state_id(), a, b}];
    int matching = 0;
    for (std::size_t j = 0; j < state.size(); ++j) matching += state[j] == optimum_.state[j];
    const double state_part = static_cast<double>(matching) / static_cast<double>(state.size());
    return 0.5 + 0.3 * state_part + (b == optimum_.action[static_cast<std::size_t>(a)] ? 0.2 : 0.05 * b / space_.source_actions);
  }
  double fitness(const IntertaskMapping& m) override {
    // Uncounted here (the scores a search asks for are what `asked` counts).
    double sum = 0;
    for (std::size_t a = 0; a < m.action.size(); ++a) sum += score(m.state, static_cast<int>(a), m.action[a]);
    return sum / static_cast<double>(m.action.size());
  }
  std::map<std::tuple<std::string, int, int>, int> asked;

 private:
  double score(const std::vector<int>& state, int a, int b) const {
    int matching = 0;
    for (std::size_t j = 0; j < state.size(); ++j) matching += state[j] == optimum_.state[j];
    return 0.5 + 0.3 * static_cast<double>(matching) / static_cast<double>(state.size()) +
           (b == optimum_.action[static_cast<std::size_t>(a)] ? 0.2 : 0.05 * b / space_.source_actions);
  }
  MappingSpace space_;
  IntertaskMapping optimum_;
};

using testing::HashFitness;

ExactActionsSettings exact(const std::string& search) {
  ExactActionsSettings s;
  s.search = search;
  return s;
}

TEST(ExactActions, FindsTheToyOptimumSolvingEachStateMappingOnce) {
  const IntertaskMapping optimum{{0, 1, 0, 1}, {1, 0, 2, 0, 2}};
  for (const std::string search : {"game", "rmhc"}) {
    ToyFitness fitness(kMountainCar, optimum);
    const SearchResult r = ExactActionsSearch(exact(search)).run(fitness, 240, 7);
    EXPECT_EQ(r.best, optimum) << search;
    EXPECT_NEAR(r.fitness, 1.0, 1e-12) << search;
    // 2^4 state mappings: all solved once each, then it stops, long before 240 FEs.
    EXPECT_LE(r.fes, 16) << search;
    for (const auto& [key, n] : fitness.asked) EXPECT_EQ(n, 1) << search << " " << std::get<0>(key);
    EXPECT_EQ(static_cast<long>(fitness.asked.size()), r.fes * 15) << search;
  }
  // A space too big to exhaust in the budget (4^6 = 4096 state mappings): the climb finds it.
  const MappingSpace big{6, 4, 5, 3};
  const IntertaskMapping far{{3, 1, 0, 2, 2, 1}, {2, 0, 1, 1, 2}};
  for (const std::string search : {"game", "rmhc"}) {
    ToyFitness fitness(big, far);
    const SearchResult r = ExactActionsSearch(exact(search)).run(fitness, 400, 3);
    EXPECT_EQ(r.best, far) << search;
    EXPECT_LE(r.fes, 400);
    EXPECT_LE(r.fes_to_best, r.fes);
  }
}

TEST(ExactActions, CountsFesAndNetworkTuplesByHand) {
  // The toy costs 1 per score: each state mapping solved is one FE and u x v = 15 tuples.
  HashFitness fitness(kMountainCar);
  const SearchResult r = ExactActionsSearch(exact("rmhc")).run(fitness, 5, 11);
  EXPECT_EQ(r.fes, 5);
  EXPECT_EQ(r.network_tuples, 5 * 15);
  EXPECT_EQ(r.network_tuples_to_best, r.fes_to_best * 15);
  ASSERT_EQ(r.trace.size(), 5u);
  EXPECT_EQ(r.trace.back(), r.fitness);
  EXPECT_EQ(r.fitness, fitness.fitness(r.best));  // the assembled mapping's fitness
  // Exhausting the 16 state mappings costs what MASTER costs: 16 x 15.
  HashFitness all(kMountainCar);
  const SearchResult e = ExactActionsSearch().run(all, 1000, 11);
  EXPECT_EQ(e.fes, 16);
  EXPECT_EQ(e.network_tuples, MasterSearch().run(all, 0, 0).network_tuples);
  EXPECT_EQ(e.network_tuples, 240);
}

TEST(ExactActions, SolvesTiesToTheLowestIndex) {
  class Flat final : public MappingFitness {
   public:
    MappingSpace space() const override { return {2, 2, 3, 4}; }
    double action_score(const std::vector<int>&, int a, int b) override { return a == 2 ? (b >= 1 ? 0.9 : 0.1) : 0.5; }
  } flat;
  SearchLog log("test", flat);
  std::vector<std::vector<double>> scores;
  EXPECT_EQ(solve_action_genes(log, flat.space(), {0, 1}, &scores), (std::vector<int>{0, 0, 1}));
  EXPECT_EQ(log.network_tuples(), 12);
  EXPECT_EQ(log.fes(), 0);  // scores are no FE by themselves
  EXPECT_EQ(scores[2], (std::vector<double>{0.1, 0.9, 0.9, 0.9}));
}

class RealFitnessTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const testing::SmallMountainCarProblem& problem = testing::small_mountain_car_problem();
    target_data_ = &problem.target_data;
    source_data_ = &problem.source_data;
    bank_ = &problem.bank;
  }
  static const TransitionDataset* target_data_;
  static const TransitionDataset* source_data_;
  static const TrainedBank* bank_;
};

const TransitionDataset* RealFitnessTest::target_data_ = nullptr;
const TransitionDataset* RealFitnessTest::source_data_ = nullptr;
const TrainedBank* RealFitnessTest::bank_ = nullptr;

// Every action gene vector, odometer order; the first of the fittest wins.
IntertaskMapping brute_force_actions(MappingFitness& fitness, const std::vector<int>& state) {
  const MappingSpace space = fitness.space();
  IntertaskMapping m{state, std::vector<int>(static_cast<std::size_t>(space.target_actions), 0)};
  IntertaskMapping best = m;
  double best_f = fitness.fitness(m);
  while (true) {
    int i = 0;
    while (i < space.target_actions && ++m.action[static_cast<std::size_t>(i)] == space.source_actions) m.action[static_cast<std::size_t>(i++)] = 0;
    if (i == space.target_actions) break;
    const double f = fitness.fitness(m);
    if (f > best_f) best_f = f, best = m;
  }
  return best;
}

TEST_F(RealFitnessTest, ExactActionGenesEqualABruteForceOverActionGenes) {
  MappedFitness fitness(bank_->bank, *source_data_);
  Rng rng(21);
  for (int t = 0; t < 8; ++t) {
    std::vector<int> state;
    for (int j = 0; j < 4; ++j) state.push_back(static_cast<int>(rng.below(2)));
    SearchLog log("test", fitness);
    const std::vector<int> solved = solve_action_genes(log, fitness.space(), state);
    const IntertaskMapping brute = brute_force_actions(fitness, state);
    EXPECT_EQ(solved, brute.action) << IntertaskMapping{state, {}}.state_id();
    // u x v blocks: every source tuple through the m networks of each of the v target actions.
    EXPECT_EQ(log.network_tuples(), 5L * 4 * static_cast<long>(source_data_->size()));
  }
  // Having solved all 16 state mappings, the search holds the best of all 16 x 243 mappings.
  IntertaskMapping best;
  double best_f = -1;
  for (int s = 0; s < 16; ++s) {
    const std::vector<int> state{s & 1, (s >> 1) & 1, (s >> 2) & 1, (s >> 3) & 1};
    const IntertaskMapping m = brute_force_actions(fitness, state);
    const double f = fitness.fitness(m);
    if (f > best_f) best_f = f, best = m;
  }
  const SearchResult r = ExactActionsSearch().run(fitness, 240, 5);
  EXPECT_EQ(r.best, best);
  EXPECT_NEAR(r.fitness, best_f, 1e-12);
  EXPECT_EQ(r.fes, 16);
}

TEST_F(RealFitnessTest, NetworkTuplesCountedByHand) {
  MappedFitness fitness(bank_->bank, *source_data_);
  const long n = static_cast<long>(source_data_->size());
  const SearchResult r = ExactActionsSearch(exact("rmhc")).run(fitness, 3, 2);
  // Three state mappings solved: 3 x (5 target actions x 4 networks x all N source tuples).
  EXPECT_EQ(r.fes, 3);
  EXPECT_EQ(r.network_tuples, 3 * 5 * 4 * n);
  EXPECT_EQ(r.network_tuples_to_best, r.fes_to_best * 5 * 4 * n);
  // The whole space costs what MASTER costs.
  MappedFitness again(bank_->bank, *source_data_);
  EXPECT_EQ(ExactActionsSearch().run(again, 240, 2).network_tuples, MasterSearch().run(again, 0, 0).network_tuples);
}

TEST(MapElites, FillsTheReachableCellsAndKeepsEachCellsBest) {
  for (const MappingSpace space : {kMountainCar, MappingSpace{3, 3, 4, 3}}) {
    HashFitness fitness(space);
    const SearchResult r = MapElitesSearch().run(fitness, 600, 9);
    EXPECT_EQ(r.fes, 600);
    EXPECT_EQ(fitness.seen.size(), 600u);
    std::set<std::string> ids;
    for (const auto& [m, f] : fitness.seen) ids.insert(m.id());
    EXPECT_EQ(ids.size(), 600u);  // novel: no mapping evaluated twice
    // The cells: every (distinct source actions, distinct source variables) pair possible.
    std::set<std::vector<int>> reachable;
    for (int d1 = 1; d1 <= std::min(space.source_actions, space.target_actions); ++d1)
      for (int d2 = 1; d2 <= std::min(space.source_variables, space.target_variables); ++d2) reachable.insert({d1, d2});
    std::map<std::vector<int>, std::pair<IntertaskMapping, double>> best;
    for (const auto& [m, f] : fitness.seen) {
      const std::vector<int> d = mapping_descriptors(m);
      EXPECT_TRUE(reachable.count(d));
      auto it = best.find(d);
      if (it == best.end() || f > it->second.second) best[d] = {m, f};
    }
    ASSERT_EQ(r.archive.size(), reachable.size());
    double top = 0;
    for (const ArchiveCell& cell : r.archive) {
      EXPECT_TRUE(reachable.count(cell.descriptors));
      EXPECT_EQ(cell.descriptors, mapping_descriptors(cell.elite));
      EXPECT_EQ(cell.elite, best.at(cell.descriptors).first);
      EXPECT_EQ(cell.fitness, best.at(cell.descriptors).second);
      top = std::max(top, cell.fitness);
    }
    EXPECT_EQ(r.fitness, top);  // the best is the best elite
    for (std::size_t i = 1; i < r.archive.size(); ++i) EXPECT_LT(r.archive[i - 1].descriptors, r.archive[i].descriptors);
  }
}

TEST(MapElites, TheSameSeedGivesTheSameArchive) {
  auto run = [](std::uint64_t seed) {
    HashFitness fitness(MappingSpace{5, 3, 5, 4});
    return MapElitesSearch().run(fitness, 150, seed);
  };
  const SearchResult a = run(4), b = run(4), c = run(5);
  ASSERT_EQ(a.archive.size(), b.archive.size());
  for (std::size_t i = 0; i < a.archive.size(); ++i) {
    EXPECT_EQ(a.archive[i].descriptors, b.archive[i].descriptors);
    EXPECT_EQ(a.archive[i].elite, b.archive[i].elite);
    EXPECT_EQ(a.archive[i].fitness, b.archive[i].fitness);
  }
  EXPECT_EQ(a.trace, b.trace);
  EXPECT_EQ(a.comparisons, b.comparisons);
  EXPECT_NE(a.trace, c.trace);
}

TEST(SearchersBeyondGame, AreRegisteredWithTheirSettings) {
  const auto names = searcher_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "exact-actions"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "map-elites"), names.end());
  const auto e = make_searcher("exact-actions", {{"search", "rmhc"}});
  EXPECT_EQ(e->name(), "exact-actions");
  EXPECT_EQ(e->settings_json(), (nlohmann::json{{"search", "rmhc"}}));
  const auto g = make_searcher("exact-actions", {{"population", 6}, {"mutation_rate", 0.3}});
  EXPECT_EQ(g->settings_json()["population"], 6);
  EXPECT_EQ(make_searcher("exact-actions", g->settings_json())->settings_json(), g->settings_json());
  const auto m = make_searcher("map-elites", {{"initial", 5}, {"batch", 3}, {"crossover", "one-point"}});
  EXPECT_EQ(m->name(), "map-elites");
  EXPECT_EQ(make_searcher("map-elites", m->settings_json())->settings_json(), m->settings_json());
  const auto flag = make_searcher("rmhc", {{"exact_actions", true}});
  EXPECT_EQ(flag->name(), "exact-actions");
  EXPECT_EQ(flag->settings_json(), (nlohmann::json{{"search", "rmhc"}}));
  EXPECT_EQ(make_searcher("game", {{"exact_actions", true}, {"population", 6}})->settings_json()["population"], 6);
  EXPECT_EQ(make_searcher("game", {{"exact_actions", false}, {"population", 6}})->name(), "game");
  EXPECT_THROW(make_searcher("game", {{"exact_actions", "yes"}}), InputError);
  EXPECT_THROW(make_searcher("rmhc", {{"exact_actions", true}, {"population", 6}}), InputError);
  EXPECT_THROW(make_searcher("game", {{"exact_actions", true}, {"population", 1}}), InputError);
  EXPECT_THROW(make_searcher("exact-actions", {{"search", "anneal"}}), InputError);
  EXPECT_THROW(make_searcher("exact-actions", {{"pop", 3}}), InputError);
  EXPECT_THROW(make_searcher("exact-actions", {{"population", 1}}), InputError);
  EXPECT_THROW(make_searcher("map-elites", {{"batch", 0}}), InputError);
  EXPECT_THROW(make_searcher("map-elites", {{"mutation", 0.1}}), InputError);
  EXPECT_THROW(make_searcher("map-elites", {{"initial", "many"}}), InputError);
  HashFitness fitness(kMountainCar);
  EXPECT_THROW(MapElitesSearch().run(fitness, 0, 1), InputError);
  EXPECT_THROW(ExactActionsSearch().run(fitness, 0, 1), InputError);
}

// `game evolve` in-process: the new algorithms and --settings, on a tiny problem.
int run_game(const std::vector<std::string>& args, std::string* err) {
  const testing::Ran r = testing::game(args);
  *err = r.err;
  return r.status;
}

TEST(SearchersBeyondGame, RunFromGameEvolveWithSettings) {
  game::testing::ScratchDir dir;
  const std::string d3 = dir.file("d3.pt"), d2 = dir.file("d2.pt"), m = dir.file("m.pt"), grid = dir.file("grid.json");
  std::string err;
  ASSERT_EQ(run_game({"data", "collect", "--env", "mc3d", "--episodes", "2", "--random", "--max-steps", "1000", "--seed", "1", "--out", d3}, &err), 0)
      << err;
  ASSERT_EQ(run_game({"data", "collect", "--env", "mc2d", "--episodes", "2", "--random", "--seed", "1", "--out", d2}, &err), 0) << err;
  write_file_atomically(
      grid, std::string(R"({"hidden_layers": [[6]], "activations": ["relu"], "learning_rates": [0.01], "epochs": [2], "refit_restarts": 1})"));
  ASSERT_EQ(run_game({"models", "train", "--data", d3, "--out", m, "--grid", grid, "--folds", "0"}, &err), 0) << err;
  const std::vector<std::string> problem{"evolve", "--models", m, "--source", d2, "--trials", "2", "--fes", "40"};
  auto evolve = [&](const std::string& algo, const std::string& settings, const std::string& out) {
    std::vector<std::string> args = problem;
    args.insert(args.end(), {"--algo", algo, "--out", out});
    if (!settings.empty()) args.insert(args.end(), {"--settings", settings});
    return run_game(args, &err);
  };
  ASSERT_EQ(evolve("exact-actions", R"({"search": "rmhc"})", dir.file("e.json")), 0) << err;
  const nlohmann::json e = nlohmann::json::parse(read_file(dir.file("e.json")));
  EXPECT_EQ(e["algorithm"], "exact-actions");
  EXPECT_EQ(e["settings"]["search"], "rmhc");
  for (const auto& t : e["trials"]) {
    EXPECT_LE(t["fes"].get<long>(), 16);
    EXPECT_GT(t["network_tuples"].get<long>(), 0);
    EXPECT_LE(t["network_tuples_to_best"].get<long>(), t["network_tuples"].get<long>());
  }
  ASSERT_EQ(evolve("map-elites", R"({"batch": 4, "initial": 8})", dir.file("me.json")), 0) << err;
  const nlohmann::json me = nlohmann::json::parse(read_file(dir.file("me.json")));
  EXPECT_EQ(me["settings"]["batch"], 4);
  for (const auto& t : me["trials"]) {
    EXPECT_EQ(t["fes"], 40);
    ASSERT_FALSE(t["archive"].empty());
    double top = 0;
    for (const auto& cell : t["archive"]) top = std::max(top, cell["fitness"].get<double>());
    EXPECT_EQ(top, t["fitness"].get<double>());
  }
  EXPECT_EQ(evolve("map-elites", "[1]", dir.file("x.json")), 2);
  EXPECT_NE(err.find("--settings must be a JSON object"), std::string::npos) << err;
  EXPECT_EQ(evolve("map-elites", R"({"batch": 0})", dir.file("x.json")), 2);
  EXPECT_NE(err.find("batch must be >= 1"), std::string::npos) << err;
  EXPECT_EQ(evolve("exact-actions", R"({"search": "anneal"})", dir.file("x.json")), 2);
  EXPECT_NE(err.find("'game' or 'rmhc'"), std::string::npos) << err;
  EXPECT_EQ(evolve("game", R"({"population": 6})", dir.file("g.json")), 0) << err;
  EXPECT_EQ(nlohmann::json::parse(read_file(dir.file("g.json")))["settings"]["population"], 6);
}

}  // namespace
}  // namespace game
