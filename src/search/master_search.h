#pragma once
// MASTER (Taylor, Kuhlmann & Stone 2008): exhaustive. For every one of the n^m state mappings
// it scores every one of the u x v single action mappings (target action a -> source action
// b), one FE each (MC2D -> MC3D: 2^4 x 3 x 5 = 240). A state mapping's score is the mean of its
// u x v scores; the best state mapping wins, and its action mapping takes, for each target
// action, the source action with the best single score; the result keeps the u x v scores of
// the best state mapping (their mean is MASTER's score as the paper reports it, 0.999946, not
// the assembled mapping's fitness). Comparisons: one per scored single
// action mapping. The answer exists only at the end, so FEs to the best are all of them. The count explodes (Keepaway 3v2 -> 4v3: 13^19 x 3 x 4), so
// it refuses beyond `limit` FEs unless told to go on.

#include "search/searcher.h"

namespace game {

struct MasterSettings {
  double limit = 1e7;  // FEs it will run without force
  bool force = false;
};

class MasterSearch final : public Searcher {
 public:
  explicit MasterSearch(const MasterSettings& settings = {});
  std::string name() const override { return "master"; }
  nlohmann::json settings_json() const override;
  // The budget is ignored: MASTER always does its full count.
  SearchResult run(MappingFitness& fitness, long budget_fes, std::uint64_t seed) const override;
  bool deterministic() const override { return true; }
  bool ranks_by_fitness() const override { return false; }

  // n^m x u x v, as a double (it overflows integers for Keepaway).
  static double count(const MappingSpace& space);

 private:
  MasterSettings settings_;
};

}  // namespace game
