#include "search/search_log.h"

namespace game {

SearchLog::SearchLog(std::string algorithm, MappingFitness& fitness) : fitness_(fitness), start_(std::chrono::steady_clock::now()) {
  result_.algorithm = std::move(algorithm);
}

void SearchLog::record_best(const IntertaskMapping& mapping, double fitness) {
  if (!have_best_ || fitness > result_.fitness) {
    have_best_ = true;
    result_.best = mapping;
    result_.fitness = fitness;
    result_.fes_to_best = fes_;
    result_.comparisons_to_best = comparisons_;
  }
}

double SearchLog::evaluate(const IntertaskMapping& mapping) {
  const double f = fitness_.fitness(mapping);
  ++fes_;
  record_best(mapping, f);
  result_.trace.push_back(result_.fitness);
  return f;
}

void SearchLog::count_fes(long fes, double best_after) {
  for (long i = 0; i < fes; ++i) result_.trace.push_back(best_after);
  fes_ += fes;
}

void SearchLog::set_best(const IntertaskMapping& mapping, double fitness) {
  if (!have_best_ || mapping != result_.best) {
    result_.fes_to_best = fes_;
    result_.comparisons_to_best = comparisons_;
  }
  have_best_ = true;
  result_.best = mapping;
  result_.fitness = fitness;
}

SearchResult SearchLog::finish() {
  result_.fes = fes_;
  result_.comparisons = comparisons_;
  result_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return result_;
}

}  // namespace game
