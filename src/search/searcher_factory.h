#pragma once
// Searchers by name with their settings as JSON, for the CLI and the Python bindings:
//   "game":   {"population", "crossover_rate", "mutation_rate", "crossover" ("fusion" |
//              "one-point"), "tournament", "elite"} (missing keys: the Mountain Car defaults)
//   "rmhc":   {}
//   "master": {"limit", "force"}
//   "exact-actions": {"search" ("game" | "rmhc"), and GAME's keys for the state search}
//              (exact_actions_search.h); "game" and "rmhc" with "exact_actions": true are
//              exact-actions with that state search (named "exact-actions")
//   "map-elites": {"initial", "batch", "crossover_rate", "mutation_rate", "crossover"}
//              (map_elites_search.h)
// Throws InputError for an unknown name, an unknown key or a value of the wrong type.
// A new searcher is one file and one line in the registry (searcher_factory.cpp), or, from
// outside the library (a test, a plug-in), one register_searcher call.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "search/searcher.h"

namespace game {

using SearcherFactory = std::function<std::unique_ptr<Searcher>(const nlohmann::json& settings)>;

// Adds `name` after the built-in searchers; a name registered twice is a ProgrammingError.
void register_searcher(const std::string& name, SearcherFactory factory);

std::unique_ptr<Searcher> make_searcher(const std::string& name, const nlohmann::json& settings = nlohmann::json::object());
std::vector<std::string> searcher_names();

}  // namespace game
