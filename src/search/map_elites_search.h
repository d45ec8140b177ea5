#pragma once
// MAP-Elites over intertask mappings (`--algo map-elites`; Mouret & Clune 2015, with the
// user-facing model of pyribs and EvoTorch: an archive of cells, each holding its elite, and
// emitters that vary elites). Quality diversity: it keeps the best mapping of every kind, not
// only the best mapping.
//   - Descriptors, needing no domain knowledge, both small integers so the grid is exact:
//     [0] the number of distinct source actions the action genes use (1..min(u, v)) and
//     [1] the number of distinct source variables the state genes use (1..min(n, m)).
//     A cell is one pair; its elite is the fittest mapping evaluated with those descriptors
//     (the first found on a tie: a newcomer replaces the elite only if strictly fitter).
//   - `initial` uniform random mappings first, evaluated as one batch.
//   - Then batches of `batch` children, each batch evaluated at once and then inserted in
//     order. A child: one elite drawn from the archive by GAME's tournament of `tournament`
//     over the elites' fitness (1: uniformly, as classic MAP-Elites draws); with probability
//     `crossover_rate` a second, different elite drawn likewise (redrawn up to 10 times) and
//     GAME's crossover of the two (`crossover`: fusion, one child, or one-point, two; inside one
//     chromosome, state or action with equal odds), else a copy of the first; then GAME's
//     uniform mutation of every gene with rate `mutation_rate`. With `novel`, a child equal to
//     a mapping already evaluated (in an earlier batch or this one) is mutated again, up to 100
//     times, rather than spend an FE to learn nothing (GAME's mutation leaves about a third of
//     the children unchanged at rate 0.14 on Mountain Car's 9 genes). Each child costs one FE.
//   - Defaults (tuned on Mountain Car with --seed 99, 30 trials of 240 FEs, not the seed the
//     measurements use): 20 initial, batches of 10, tournament 2, GAME's p_c 0.8 and p_m 0.14,
//     fusion, novel. Without novelty 22/30 trials found the best mapping, with it 29/30;
//     tournament 2 took the FEs to the best from 143 to 79 (30/30) and filled 5.9 of the 6
//     cells; larger tournaments were a little faster and filled fewer cells.
//   - The budget is in FEs like the others (the last batch may be cut short); the best
//     mapping is the best elite (which is the best mapping evaluated).
// Comparisons: k - 1 per tournament, one per distinct-parent check, per crossover, per mutation
// (the novelty redraws included), and one per insertion into an occupied cell. SearchResult::archive holds every cell's elite, in the
// order of the descriptors. The same seed gives the same archive.

#include "search/game_search.h"
#include "search/searcher.h"

namespace game {

struct MapElitesSettings {
  int initial = 20;
  int batch = 10;
  int tournament = 2;  // parents by tournaments of this size over the elites (1: uniform, classic MAP-Elites)
  double crossover_rate = 0.8;
  double mutation_rate = 0.14;
  CrossoverKind crossover = CrossoverKind::Fusion;
  bool novel = true;  // a child equal to a mapping evaluated before is mutated again

  // The keys initial, batch, tournament, crossover_rate, mutation_rate, crossover ("fusion" |
  // "one-point"), novel; an unknown key throws InputError naming it.
  static MapElitesSettings from_json(const nlohmann::json& j);
  nlohmann::json to_json() const;
};

// [distinct source actions in the action genes, distinct source variables in the state genes].
std::vector<int> mapping_descriptors(const IntertaskMapping& mapping);

class MapElitesSearch final : public Searcher {
 public:
  // Throws InputError naming the first setting out of range.
  explicit MapElitesSearch(const MapElitesSettings& settings = {});
  std::string name() const override { return "map-elites"; }
  nlohmann::json settings_json() const override;
  SearchResult run(MappingFitness& fitness, long budget_fes, std::uint64_t seed) const override;

 private:
  MapElitesSettings settings_;
};

}  // namespace game
