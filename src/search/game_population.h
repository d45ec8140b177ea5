#pragma once
// One GAME population, a generation at a time (the algorithm is game_search.h's): GameSearch
// runs one to its budget; the island model (island_game.h) runs one per island and moves
// mappings between them. Every FE and comparison is counted in the SearchLog it is given.

#include <cstdint>
#include <utility>
#include <vector>

#include "search/game_search.h"
#include "search/search_log.h"
#include "util/random.h"

namespace game {

class GamePopulation {
 public:
  // The initial population: min(population, budget_fes) uniform random mappings of `space`,
  // evaluated. `settings` are GameSearch-validated; `log` outlives the population.
  GamePopulation(const GameSettings& settings, SearchLog& log, const MappingSpace& space, long budget_fes, std::uint64_t seed);

  // One generation (elites, then children evaluated as one batch), cut short at the budget.
  void generation(long budget_fes);
  bool spent(long budget_fes) const { return log_.fes() >= budget_fes; }

  // The fittest mapping now in the population (the first of equals) and its fitness.
  std::pair<IntertaskMapping, double> best() const;
  double worst_fitness() const;
  // A migrant from another island (already evaluated there: no FE) replaces the least fit
  // mapping if it is strictly fitter (pagmo's fair replacement); returns whether it did.
  bool immigrate(const IntertaskMapping& mapping, double fitness);

 private:
  GameSettings settings_;
  SearchLog& log_;
  MappingSpace space_;
  Rng rng_;
  std::vector<IntertaskMapping> population_;
  std::vector<double> scores_;
};

}  // namespace game
