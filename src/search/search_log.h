#pragma once
// The counters every search keeps, as the paper defines them: one fitness evaluation (FE) per
// full mapping the algorithm asks to evaluate (repeats included: a cache saves time, never
// FEs), one comparison each time two mappings are compared and each mutation or crossover.
// The log also keeps the best mapping, its fitness, the FE at which it was found (after
// which the best never changes: the search's convergence), and the best fitness after every FE.

#include <chrono>
#include <string>
#include <vector>

#include "search/mapping_fitness.h"

namespace game {

struct SearchResult {
  std::string algorithm;
  IntertaskMapping best;
  double fitness = 0;
  long fes = 0;
  long comparisons = 0;
  long fes_to_best = 0;
  long comparisons_to_best = 0;  // comparisons made when the best was found (the paper's count)
  double seconds = 0;
  std::vector<double> trace;  // best fitness after FE 1, 2, ...
  // Population searches: (FEs so far, best fitness in the current population) per generation.
  std::vector<std::pair<long, double>> generations;
  // MASTER: the score of every single action mapping (target action a -> source action b) of
  // its best state mapping, [a][b]; empty for other searches. Their mean is the score the paper
  // reports for MASTER, and they weight MASTER's blended transfer agent.
  std::vector<std::vector<double>> action_scores;
};

class SearchLog {
 public:
  SearchLog(std::string algorithm, MappingFitness& fitness);

  // One FE: evaluates, updates the best (a strictly better fitness replaces it).
  double evaluate(const IntertaskMapping& mapping);
  // FEs that action scores stand for (MASTER counts one per single action mapping scored).
  void count_fes(long fes, double best_after);
  void count_comparisons(long n = 1) { comparisons_ += n; }
  // For operators that count as they go (tournaments, sorts).
  long& comparison_counter() { return comparisons_; }
  void log_generation(double population_best) { result_.generations.emplace_back(fes_, population_best); }
  // Sets the best without comparing fitness, for searches that choose by another criterion
  // (MASTER picks by mean single-action score); fes_to_best moves only if the mapping changes.
  void set_best(const IntertaskMapping& mapping, double fitness);

  long fes() const { return fes_; }
  long comparisons() const { return comparisons_; }
  MappingFitness& fitness() { return fitness_; }
  SearchResult finish();

 private:
  void record_best(const IntertaskMapping& mapping, double fitness);

  SearchResult result_;
  MappingFitness& fitness_;
  long fes_ = 0;
  long comparisons_ = 0;
  bool have_best_ = false;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace game
