#pragma once
// The counters every search keeps, as the paper defines them: one fitness evaluation (FE) per
// full mapping the algorithm asks to evaluate (repeats included: a cache saves time, never
// FEs), one comparison each time two mappings are compared and each mutation or crossover.
// The log also keeps the best mapping, its fitness, the FE at which it was found (after
// which the best never changes: the search's convergence), and the best fitness after every FE.
// Beside FEs it counts the cost in network-tuple evaluations (MappingFitness::action_cost):
// the work an FE stands for, the same with or without the cache, so that searchers that spend
// an FE differently (MASTER's single action scores, exact action genes) compare fairly.

#include <chrono>
#include <string>
#include <vector>

#include "search/mapping_fitness.h"

namespace game {

struct ArchiveCell {
  std::vector<int> descriptors;
  IntertaskMapping elite;
  double fitness = 0;
};

struct SearchResult {
  std::string algorithm;
  IntertaskMapping best;
  double fitness = 0;
  long fes = 0;
  long comparisons = 0;
  long fes_to_best = 0;
  long comparisons_to_best = 0;  // comparisons made when the best was found (the paper's count)
  long network_tuples = 0;       // network-tuple evaluations, all of the search
  long network_tuples_to_best = 0;
  double seconds = 0;
  // The fitness of the search's incumbent after FE 1, 2, ...: the best so far for a search that
  // ranks by the fitness (Searcher::ranks_by_fitness), MASTER's pick by its own score otherwise.
  std::vector<double> trace;
  // Population searches: (FEs so far, best fitness in the current population) per generation.
  std::vector<std::pair<long, double>> generations;
  // MASTER: the score of every single action mapping (target action a -> source action b) of
  // its best state mapping, [a][b]; empty for other searches. Their mean is the score the paper
  // reports for MASTER, and they weight MASTER's blended transfer agent.
  std::vector<std::vector<double>> action_scores;
  // Quality-diversity searches: every cell's elite; empty for other searches.
  std::vector<ArchiveCell> archive;
};

class SearchLog {
 public:
  SearchLog(std::string algorithm, MappingFitness& fitness);

  // One FE: evaluates, updates the best (a strictly better fitness replaces it).
  double evaluate(const IntertaskMapping& mapping);
  // One FE per mapping, through MappingFitness::fitness_batch; counted as evaluate() would
  // count them one after another (the same trace and best). made_at[i], when given, is the
  // comparison count when mapping i was made, so a best found in the batch records the
  // comparisons it took, as if it had been evaluated then.
  std::vector<double> evaluate_batch(const std::vector<IntertaskMapping>& mappings, const std::vector<long>& made_at = {});
  // A single action score: costs network-tuple evaluations but no FE (count_fes says what the
  // scores stand for).
  double score_action(const std::vector<int>& state, int target_action, int source_action);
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
  long network_tuples() const { return network_tuples_; }
  // The fitness of a mapping assembled from scores already counted: no FE, no cost.
  double uncounted_fitness(const IntertaskMapping& mapping) { return fitness_.fitness(mapping); }
  SearchResult finish();

 private:
  void record_best(const IntertaskMapping& mapping, double fitness, long comparisons);
  void count_fe(const IntertaskMapping& mapping, double fitness, long comparisons);

  SearchResult result_;
  MappingFitness& fitness_;
  long fes_ = 0;
  long comparisons_ = 0;
  long network_tuples_ = 0;
  bool have_best_ = false;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace game
