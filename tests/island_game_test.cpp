// GAME as an island model (search/island_game.h) on a toy fitness, in one process: the total
// FE budget, the ring's migrations and what they leave in the islands' populations, one
// island being plain GAME, reproducibility. (Over 2 MPI ranks: experiment_test's Mpi cases.)

#include <gtest/gtest.h>

#include <memory>

#include "hash_fitness.h"
#include "search/game_search.h"
#include "search/island_game.h"
#include "util/errors.h"
#include "util/random.h"
#include "util/seed_streams.h"

namespace game {
namespace {

const MappingSpace kSpace{4, 2, 5, 3};  // Mountain Car 2D -> 3D

FitnessMaker hash_fitness() {
  return [] { return std::make_unique<testing::HashFitness>(kSpace); };
}

TEST(IslandGame, TwoIslandsSpendTheTotalBudgetAndMigrateInARing) {
  const GameSettings game{8, 0.8, 0.14, CrossoverKind::Fusion, 3, 1};
  LocalCluster one;
  const nlohmann::json r = run_island_game(game, {2, 3}, hash_fitness(), 241, 7, one);
  ASSERT_EQ(r["islands"].size(), 2u);
  EXPECT_EQ(r["islands"][0]["budget"], 121);  // 241 FEs: one more for the first island
  EXPECT_EQ(r["islands"][1]["budget"], 120);
  EXPECT_EQ(r["islands"][0]["fes"].get<long>() + r["islands"][1]["fes"].get<long>(), 241);
  EXPECT_EQ(r["fes"], 241);
  EXPECT_EQ(r["islands"][0]["trace"].size(), 121u);
  ASSERT_FALSE(r["migrations"].empty());
  bool accepted = false;
  for (const auto& m : r["migrations"]) {
    EXPECT_EQ(m["from"].get<int>(), (m["to"].get<int>() + 1) % 2);
    EXPECT_EQ(m["generation"].get<int>() % 3, 0);  // every 3 generations
    if (!m["accepted"].get<bool>()) continue;
    accepted = true;
    // The migrant is in the island's population from then on: with an elite, the population's
    // best after the next generation is at least the migrant's fitness.
    const auto& generations = r["islands"][m["to"].get<std::size_t>()]["generations"];
    const auto next = m["generation"].get<std::size_t>();  // generations[g] is the population after generation g + 1
    if (next < generations.size()) {
      EXPECT_GE(generations[next][1].get<double>(), m["fitness"].get<double>());
    }
  }
  EXPECT_TRUE(accepted);
  double best = 0;
  for (const auto& island : r["islands"]) best = std::max(best, island["fitness"].get<double>());
  EXPECT_EQ(r["fitness"].get<double>(), best);
  nlohmann::json again = run_island_game(game, {2, 3}, hash_fitness(), 241, 7, one), first = r;  // the same seed, the same run
  for (auto* j : {&again, &first})
    for (auto& island : (*j)["islands"]) island.erase("seconds");
  EXPECT_EQ(again, first);
}

TEST(IslandGame, OneIslandIsPlainGameFromItsSeed) {
  const GameSettings game = GameSettings{};
  LocalCluster one;
  const nlohmann::json r = run_island_game(game, {1, 2}, hash_fitness(), 240, 11, one);
  EXPECT_TRUE(r["migrations"].empty());
  testing::HashFitness fitness(kSpace);
  const SearchResult plain = GameSearch(game).run(fitness, 240, derive_seed(11, seed_streams::kIsland, 0));
  EXPECT_EQ(r["islands"][0]["trace"].get<std::vector<double>>(), plain.trace);
  EXPECT_EQ(r["state"].get<std::vector<int>>(), plain.best.state);
  EXPECT_EQ(r["islands"][0]["comparisons"].get<long>(), plain.comparisons);
}

TEST(IslandGame, RefusesBadSettingsByName) {
  LocalCluster one;
  EXPECT_THROW(run_island_game(GameSettings{}, {0, 2}, hash_fitness(), 240, 1, one), InputError);
  EXPECT_THROW(run_island_game(GameSettings{}, {2, 0}, hash_fitness(), 240, 1, one), InputError);
  EXPECT_THROW(run_island_game(GameSettings{}, {4, 2}, hash_fitness(), 3, 1, one), InputError);
}

}  // namespace
}  // namespace game
