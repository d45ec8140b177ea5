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
//     order. A child: one elite drawn uniformly from the archive; with probability
//     `crossover_rate` a second, different elite drawn uniformly (redrawn up to 10 times) and
//     GAME's crossover of the two (`crossover`: fusion, one child, or one-point, two; inside one
//     chromosome, state or action with equal odds), else a copy of the first; then GAME's
//     uniform mutation of every gene with rate `mutation_rate`. Each child costs one FE.
//   - The budget is in FEs like the others (the last batch may be cut short); the best
//     mapping is the best elite (which is the best mapping evaluated).
// Comparisons: one per distinct-parent check, per crossover, per mutated child, and one per
// insertion into an occupied cell. SearchResult::archive holds every cell's elite, in the
// order of the descriptors. The same seed gives the same archive.

#include "search/game_search.h"
#include "search/searcher.h"

namespace game {

struct MapElitesSettings {
  int initial = 20;
  int batch = 10;
  double crossover_rate = 0.5;
  double mutation_rate = 0.2;
  CrossoverKind crossover = CrossoverKind::Fusion;

  // The keys initial, batch, crossover_rate, mutation_rate, crossover ("fusion" |
  // "one-point"); an unknown key throws InputError naming it.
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
