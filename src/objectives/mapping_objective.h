#pragma once
// An offline score of whole mappings behind the searchers' interface (search/mapping_fitness.h),
// higher is better, so GAME, GAME-RMHC and MAP-Elites can optimise it like the paper's fitness.
// Scores that are not sums over action genes (the transferred-value and model-rollout scores)
// refuse action_score: MASTER and exact-actions, which need per-action scores, say so. An
// objective's cost counts its value-function evaluations; fitness_batch spreads a population
// over set_threads() threads with the same values as one mapping at a time.

#include <string>
#include <vector>

#include "search/mapping_fitness.h"

namespace game {

class MappingObjective : public MappingFitness {
 public:
  MappingObjective(MappingSpace space, std::string name) : space_(space), name_(std::move(name)) {}

  MappingSpace space() const override { return space_; }
  double action_score(const std::vector<int>& state, int target_action, int source_action) override;
  long fitness_cost(const IntertaskMapping&) const override { return cost_per_mapping(); }
  std::vector<double> fitness_batch(const std::vector<IntertaskMapping>& mappings) override;

  // The score of one mapping; must be safe to call from several threads at once.
  virtual double score(const IntertaskMapping& mapping) const = 0;
  double fitness(const IntertaskMapping& mapping) override { return score(mapping); }
  virtual long cost_per_mapping() const = 0;

  const std::string& name() const { return name_; }
  void set_threads(int threads) { threads_ = threads < 1 ? 1 : threads; }

 private:
  MappingSpace space_;
  std::string name_;
  int threads_ = 1;
};

}  // namespace game
