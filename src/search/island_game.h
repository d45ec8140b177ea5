#pragma once
// GAME as an island model, after pagmo2's archipelago with a ring topology: `islands`
// populations (GamePopulation, each of GameSettings::population mappings) evolve side by
// side; every `interval` generations each island sends its best mapping to the next island
// of the ring (i -> i + 1 mod N), where it replaces the least fit mapping if it is fitter
// (fair replacement; a migrant costs no FE, it was evaluated where it came from). The FE
// budget is the total over the islands: island i gets total / N FEs, plus one for the first
// total mod N islands.
//
// Island i runs on rank i mod K of `ranks` (distributed/cluster.h), the islands of one rank
// one after another, and the migrations are synchronous, so the result depends on the seed
// and settings only, never on K. Island i's seed is derive_seed(seed, kIsland, i).

#include <cstdint>
#include <functional>
#include <memory>

#include <nlohmann/json.hpp>

#include "distributed/cluster.h"
#include "search/game_search.h"

namespace game {

struct IslandSettings {
  int islands = 2;
  int interval = 5;  // generations between migrations

  // Throws InputError naming the setting out of range.
  void validate() const;
  nlohmann::json to_json() const;
};

// One fitness per island (each its own cache), made on the rank that runs the island.
using FitnessMaker = std::function<std::unique_ptr<MappingFitness>()>;

// Every rank calls it. On the root: {"fitness", "state", "action" (the best over all islands),
// "best_island", "fes" (the total), "islands": [{"island", "rank", "seed", "budget", "fitness",
// "state", "action", "fes", "fes_to_best", "comparisons", "network_tuples", "seconds", "trace",
// "generations": [[fes, population best], ...]}], "migrations": [{"epoch", "generation",
// "from", "to", "fitness", "state", "action", "accepted"}]}; on the other ranks, null.
nlohmann::json run_island_game(const GameSettings& game, const IslandSettings& islands, const FitnessMaker& make_fitness, long total_fes,
                               std::uint64_t seed, Cluster& ranks);

}  // namespace game
