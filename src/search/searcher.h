#pragma once
// One interface for the mapping searches (the registered ones are listed by searcher_names()
// in searcher_factory.cpp: GAME, GAME-RMHC, MASTER, exact-actions, MAP-Elites): settings are
// validated by the constructor; run() takes the fitness, a budget in FEs and a seed, and the same seed
// gives the same result.

#include <cstdint>
#include <memory>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "search/search_log.h"

namespace game {

class Searcher {
 public:
  virtual ~Searcher() = default;
  virtual std::string name() const = 0;
  virtual nlohmann::json settings_json() const = 0;
  virtual SearchResult run(MappingFitness& fitness, long budget_fes, std::uint64_t seed) const = 0;
  // A searcher whose result does not depend on the seed (MASTER) needs one trial.
  virtual bool deterministic() const { return false; }
  // Whether it keeps the fittest mapping it has evaluated (its trace never falls); MASTER ranks
  // state mappings by the mean of all their single action scores instead, so the fitness of its
  // incumbent can fall when another state mapping's mean is higher.
  virtual bool ranks_by_fitness() const { return true; }
};

}  // namespace game
