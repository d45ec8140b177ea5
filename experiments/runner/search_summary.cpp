#include "experiments/runner/search_summary.h"

#include <algorithm>
#include <cmath>

#include "experiments/runner/search_objectives.h"
#include "stats/summary.h"
#include "util/errors.h"

namespace game {

const nlohmann::json& best_trial(const nlohmann::json& search) {
  const nlohmann::json* best = nullptr;
  for (const auto& t : search["trials"])
    if (!best || t["fitness"].get<double>() > (*best)["fitness"].get<double>()) best = &t;
  return *best;
}

IntertaskMapping mapping_of(const nlohmann::json& trial) { return {trial["state"].get<std::vector<int>>(), trial["action"].get<std::vector<int>>()}; }

nlohmann::json search_table(const ExperimentData& data) {
  nlohmann::json table = nlohmann::json::array();
  double overall_best = 0;
  for (const SearchPlan& plan : data.plans) {
    const auto& trials = data.searches.at(plan.name)["trials"];
    std::vector<double> fes, comparisons, tuples_to_best, tuples;
    for (const auto& t : trials) {
      fes.push_back(t["fes_to_best"].get<double>());
      comparisons.push_back(t["comparisons_to_best"].get<double>());
      tuples_to_best.push_back(t["network_tuples_to_best"].get<double>());
      tuples.push_back(t["network_tuples"].get<double>());
    }
    const nlohmann::json& best = best_trial(data.searches.at(plan.name));  // by the plan's own objective
    const double best_fitness = paper_fitness(best);
    if (plan.objective == kPaperFitness) overall_best = std::max(overall_best, best_fitness);
    table.push_back({{"algorithm", plan.name},
                     {"objective", plan.objective},
                     {"best_score", best["fitness"]},
                     {"trials", trials.size()},
                     {"mean_fes_to_best", summarize(fes).mean},
                     {"mean_comparisons_to_best", summarize(comparisons).mean},
                     {"mean_network_tuples_to_best", summarize(tuples_to_best).mean},
                     {"mean_network_tuples", summarize(tuples).mean},
                     {"best_fitness", best_fitness}});
  }
  for (auto& row : table) {
    int found = 0;
    for (const auto& t : data.searches.at(row["algorithm"].get<std::string>())["trials"])
      found += std::abs(paper_fitness(t) - overall_best) < 1e-12;
    row["found_best"] = found;
  }
  return table;
}

const nlohmann::json& table_row(const nlohmann::json& table, const std::string& searcher) {
  for (const auto& row : table)
    if (row["algorithm"] == searcher) return row;
  throw ProgrammingError("the search table has no row for searcher '" + searcher + "'");
}

nlohmann::json& table_row(nlohmann::json& table, const std::string& searcher) {
  return const_cast<nlohmann::json&>(table_row(static_cast<const nlohmann::json&>(table), searcher));
}

const TransferAgent& agent_of(const std::vector<TransferAgent>& agents, const std::string& searcher) {
  const auto found = std::find_if(agents.begin(), agents.end(), [&](const TransferAgent& x) {
    return std::find(x.found_by.begin(), x.found_by.end(), searcher) != x.found_by.end();
  });
  if (found == agents.end()) throw ProgrammingError("no transfer agent holds the mapping of searcher '" + searcher + "'");
  return *found;
}

void add_search_agents(std::vector<TransferAgent>& agents, std::size_t first, const ExperimentData& data, const std::vector<std::string>& searchers,
                       const std::string& method, const nlohmann::json& settings, const nlohmann::json& method_settings) {
  for (const std::string& searcher : searchers) {
    const nlohmann::json& best = best_trial(data.searches.at(searcher));
    const IntertaskMapping mapping = mapping_of(best);
    auto same = std::find_if(agents.begin() + static_cast<std::ptrdiff_t>(first), agents.end(),
                             [&](const TransferAgent& a) { return a.mapping && *a.mapping == mapping && a.method == method; });
    if (same == agents.end()) {
      agents.push_back({searcher, method, mapping, {searcher}, paper_fitness(best), settings});
      agents.back().method_settings = method_settings;
    } else {
      same->found_by.push_back(searcher);
      same->name += "+" + searcher;
    }
  }
}

void add_trial_mapping_agents(std::vector<TransferAgent>& agents, const ExperimentData& data, const std::vector<std::string>& searchers,
                              const std::string& method, const nlohmann::json& settings, const nlohmann::json& method_settings) {
  for (const std::string& searcher : searchers) {
    TransferAgent agent{searcher + "-trials", method, std::nullopt, {searcher}, 0, settings};
    agent.method_settings = method_settings;
    const nlohmann::json& trials = data.searches.at(searcher)["trials"];
    for (const auto& trial : trials) {
      agent.trial_mappings.push_back(mapping_of(trial));
      agent.fitness += paper_fitness(trial) / static_cast<double>(trials.size());
    }
    agents.push_back(std::move(agent));
  }
}

}  // namespace game
