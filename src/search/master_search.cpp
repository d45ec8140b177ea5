#include "search/master_search.h"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "util/errors.h"

namespace game {

MasterSearch::MasterSearch(const MasterSettings& settings) : settings_(settings) {
  if (!(settings.limit >= 1)) throw InputError(fmt::format("master: limit must be >= 1, got {}", settings.limit));
}

nlohmann::json MasterSearch::settings_json() const { return {{"limit", settings_.limit}, {"force", settings_.force}}; }

double MasterSearch::count(const MappingSpace& s) {
  return std::pow(static_cast<double>(s.source_variables), s.target_variables) * s.source_actions * s.target_actions;
}

SearchResult MasterSearch::run(MappingFitness& fitness, long, std::uint64_t) const {
  const MappingSpace space = fitness.space();
  const double total = count(space);
  if (total > settings_.limit && !settings_.force)
    throw InputError(
        fmt::format("master: {}^{} state mappings x {} x {} action pairs = {:.3g} FEs exceeds the limit of {:.3g} "
                    "(raise it or force it to go on)",
                    space.source_variables, space.target_variables, space.source_actions, space.target_actions, total, settings_.limit));
  SearchLog log(name(), fitness);
  std::vector<int> state(static_cast<std::size_t>(space.target_variables), 0);
  double best_score = -1;
  double best_fitness = 0;
  IntertaskMapping best;
  std::vector<std::vector<double>> best_scores;
  while (true) {
    IntertaskMapping candidate{state, std::vector<int>(static_cast<std::size_t>(space.target_actions), 0)};
    std::vector<std::vector<double>> scores(static_cast<std::size_t>(space.target_actions),
                                            std::vector<double>(static_cast<std::size_t>(space.source_actions)));
    double sum = 0;
    for (int a = 0; a < space.target_actions; ++a) {
      double best_single = -1;
      for (int b = 0; b < space.source_actions; ++b) {
        const double score = log.score_action(state, a, b);
        scores[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] = score;
        sum += score;
        log.count_comparisons();
        if (score > best_single) {
          best_single = score;
          candidate.action[static_cast<std::size_t>(a)] = b;
        }
      }
    }
    const double mean = sum / (space.source_actions * space.target_actions);
    const bool improved = mean > best_score;
    if (improved) {
      best_score = mean;
      best_fitness = log.uncounted_fitness(candidate);  // assembled from the scores above: no new FE
      best = candidate;
      best_scores = std::move(scores);
    }
    log.count_fes(static_cast<long>(space.source_actions) * space.target_actions, best_fitness);
    // Next state mapping, odometer order.
    int j = 0;
    while (j < space.target_variables && ++state[static_cast<std::size_t>(j)] == space.source_variables) state[static_cast<std::size_t>(j++)] = 0;
    if (j == space.target_variables) break;
  }
  // MASTER's answer exists only once every state mapping is scored: its FEs to the best are
  // all of them (the paper's 240 for Mountain Car).
  log.set_best(best, best_fitness);
  SearchResult result = log.finish();
  result.action_scores = std::move(best_scores);
  return result;
}

}  // namespace game
