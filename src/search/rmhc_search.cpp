#include "search/rmhc_search.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "search/genetic_operators.h"
#include "util/errors.h"

namespace game {

namespace {

// Redraws genes[random position] uniformly from 0..values-1 (it may keep its value).
void redraw_one_gene(std::vector<int>& genes, int values, Rng& rng) {
  if (genes.empty()) return;
  genes[rng.below(genes.size())] = static_cast<int>(rng.below(static_cast<std::uint64_t>(values)));
}

}  // namespace

nlohmann::json RmhcSearch::settings_json() const { return nlohmann::json::object(); }

SearchResult RmhcSearch::run(MappingFitness& fitness, long budget_fes, std::uint64_t seed) const {
  if (budget_fes < 1) throw InputError(fmt::format("rmhc: the FE budget must be >= 1, got {}", budget_fes));
  const MappingSpace space = fitness.space();
  Rng rng(seed);
  SearchLog log(name(), fitness);
  IntertaskMapping parent = random_mapping(space, rng);
  double parent_fitness = log.evaluate(parent);
  while (log.fes() < budget_fes) {
    IntertaskMapping child = parent;
    redraw_one_gene(child.state, space.source_variables, rng);
    redraw_one_gene(child.action, space.source_actions, rng);
    log.count_comparisons(2);  // the mutation, and child against parent
    const double child_fitness = log.evaluate(child);
    if (child_fitness > parent_fitness) {
      parent = std::move(child);
      parent_fitness = child_fitness;
    }
  }
  return log.finish();
}

}  // namespace game
