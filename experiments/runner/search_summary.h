#pragma once
// What every domain's summary says of its searches: the best trial of each, the table row of
// each searcher (Tables I and II), and the transfer agents made from their best mappings.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/runner/transfer_domain.h"

namespace game {

// The fittest trial of a search file (the first of equals).
const nlohmann::json& best_trial(const nlohmann::json& search);
IntertaskMapping mapping_of(const nlohmann::json& trial);

// One row per plan, in plan order: {"algorithm" (the plan's name), "objective", "best_score"
// (the best trial's, on the plan's objective), "trials", "mean_fes_to_best",
// "mean_comparisons_to_best", "mean_network_tuples_to_best", "mean_network_tuples",
// "best_fitness" (the paper's fitness of that best trial), "found_best"}, found_best counting
// the trials whose mapping reached the best paper fitness of the searchers on it (to 1e-12).
nlohmann::json search_table(const ExperimentData& data);

// The row of `searcher` in a search_table (a ProgrammingError when it has none).
nlohmann::json& table_row(nlohmann::json& table, const std::string& searcher);
const nlohmann::json& table_row(const nlohmann::json& table, const std::string& searcher);

// The agent whose mapping `searcher` found.
const TransferAgent& agent_of(const std::vector<TransferAgent>& agents, const std::string& searcher);

// Adds one agent per searcher's best mapping; searchers that found the same mapping share one
// agent (named "game+rmhc"), as their trials would be identical. Agents before `first` are
// never merged with (no transfer, the hand-coded mapping).
void add_search_agents(std::vector<TransferAgent>& agents, std::size_t first, const ExperimentData& data, const std::vector<std::string>& searchers,
                       const std::string& method, const nlohmann::json& settings, const nlohmann::json& method_settings = nlohmann::json::object());

// Adds one agent per searcher over its trials' mappings, named "NAME-trials": transfer trial k
// uses the best mapping of search trial k mod (its trials), so that a searcher is judged on the
// mappings it finds, not on its single best (whose lead over the others is often within 1e-4).
// Its fitness is the mean of those mappings' paper fitness.
void add_trial_mapping_agents(std::vector<TransferAgent>& agents, const ExperimentData& data, const std::vector<std::string>& searchers,
                              const std::string& method, const nlohmann::json& settings, const nlohmann::json& method_settings = nlohmann::json::object());

}  // namespace game
