#include "search/search_log.h"

namespace game {

SearchLog::SearchLog(std::string algorithm, MappingFitness& fitness) : fitness_(fitness), start_(std::chrono::steady_clock::now()) {
  result_.algorithm = std::move(algorithm);
}

void SearchLog::record_best(const IntertaskMapping& mapping, double fitness, long comparisons) {
  if (!have_best_ || fitness > result_.fitness) {
    have_best_ = true;
    result_.best = mapping;
    result_.fitness = fitness;
    result_.fes_to_best = fes_;
    result_.comparisons_to_best = comparisons;
    result_.network_tuples_to_best = network_tuples_;
  }
}

void SearchLog::count_fe(const IntertaskMapping& mapping, double fitness, long comparisons) {
  ++fes_;
  network_tuples_ += fitness_.fitness_cost(mapping);
  record_best(mapping, fitness, comparisons);
  result_.trace.push_back(result_.fitness);
}

double SearchLog::evaluate(const IntertaskMapping& mapping) {
  const double f = fitness_.fitness(mapping);
  count_fe(mapping, f, comparisons_);
  return f;
}

std::vector<double> SearchLog::evaluate_batch(const std::vector<IntertaskMapping>& mappings, const std::vector<long>& made_at) {
  std::vector<double> scores = fitness_.fitness_batch(mappings);
  for (std::size_t i = 0; i < mappings.size(); ++i) count_fe(mappings[i], scores[i], i < made_at.size() ? made_at[i] : comparisons_);
  return scores;
}

double SearchLog::score_action(const std::vector<int>& state, int target_action, int source_action) {
  network_tuples_ += fitness_.action_cost(target_action, source_action);
  return fitness_.action_score(state, target_action, source_action);
}

void SearchLog::count_fes(long fes, double best_after) {
  for (long i = 0; i < fes; ++i) result_.trace.push_back(best_after);
  fes_ += fes;
}

void SearchLog::set_best(const IntertaskMapping& mapping, double fitness) {
  if (!have_best_ || mapping != result_.best) {
    result_.fes_to_best = fes_;
    result_.comparisons_to_best = comparisons_;
    result_.network_tuples_to_best = network_tuples_;
  }
  have_best_ = true;
  result_.best = mapping;
  result_.fitness = fitness;
}

SearchResult SearchLog::finish() {
  result_.fes = fes_;
  result_.comparisons = comparisons_;
  result_.network_tuples = network_tuples_;
  result_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return result_;
}

}  // namespace game
