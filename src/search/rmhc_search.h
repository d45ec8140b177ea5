#pragma once
// GAME-RMHC: random-mutation hill climbing, a (1+1) search. One random mapping; each step the
// child is the parent with one random state gene and one random action gene redrawn
// uniformly (as GAME's mutation does, so a gene may keep its value: with few source variables
// a step often changes the action gene alone, which is how RMHC escapes the points where every
// joint change is worse), one FE; the child replaces the parent only if strictly fitter.
// Comparisons: the mutation and the child-parent comparison, two per step.

#include "search/searcher.h"

namespace game {

class RmhcSearch final : public Searcher {
 public:
  std::string name() const override { return "rmhc"; }
  nlohmann::json settings_json() const override;
  SearchResult run(MappingFitness& fitness, long budget_fes, std::uint64_t seed) const override;
};

}  // namespace game
