#pragma once
// The keys every domain's experiment config has for the stages the pipeline runs itself:
// folds, test_fraction, grid (the models), search_trials, search_fes, searchers. One reading
// for all domains, so their ranges and messages cannot drift apart.

#include <string>
#include <vector>

#include "util/config_reader.h"
#include "experiments/runner/searcher_config.h"
#include "models/grid.h"

namespace game {

// `Config` has folds, test_fraction, grid, grid_json, search_trials, search_fes, searchers.
template <typename Config>
void read_shared_keys(ConfigReader& r, Config& c, const std::vector<std::string>& required_searchers) {
  r.read("folds", c.folds, 0, 100);
  r.read("test_fraction", c.test_fraction, 0.0, 0.9);
  if (const auto& grid = r.raw("grid"); !grid.is_null()) {
    c.grid = grid_from_json(grid, r.origin() + ": grid");
    c.grid_json = grid;
  }
  r.read("search_trials", c.search_trials, 1, 100'000);
  r.read("search_fes", c.search_fes, 1L, 1'000'000'000L);
  read_searchers(r, c.searchers, required_searchers);
}

}  // namespace game
