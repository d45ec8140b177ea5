#pragma once
// What a searcher knows of the offline evaluation: the sizes of the mapping space and one
// number per (state genes, target action, source action). Tests plug toy fitnesses in here;
// the real one (src/fitness/mapped_fitness.h) runs the target task's transition networks.
//
// Searchers never call these directly: every evaluation goes through SearchLog
// (search_log.h), which counts it, in FEs as the paper defines them and in network-tuple
// evaluations (what an evaluation costs without a cache).

#include <vector>

#include "mapping/intertask_mapping.h"

namespace game {

class MappingFitness {
 public:
  virtual ~MappingFitness() = default;

  virtual MappingSpace space() const = 0;

  // Mean over target variables j of (1 - MSE of network (target_action, j)) on the source
  // tuples of source_action, mapped by the state genes: the score of one single action
  // mapping target_action -> source_action, as MASTER uses it.
  virtual double action_score(const std::vector<int>& state, int target_action, int source_action) = 0;

  // What action_score costs uncached, in (network, tuple) evaluations: the real fitness pushes
  // source_action's tuples through target_action's m networks. Toys cost 1 per score.
  virtual long action_cost(int /*target_action*/, int /*source_action*/) const { return 1; }

  // The fitness of a full mapping: the mean of 1 - MSE over all v x m networks, which is the
  // mean of its action genes' scores (each target action has m networks). Virtual so that a
  // non-separable objective can replace it.
  virtual double fitness(const IntertaskMapping& mapping) {
    double sum = 0;
    for (std::size_t a = 0; a < mapping.action.size(); ++a) sum += action_score(mapping.state, static_cast<int>(a), mapping.action[a]);
    return sum / static_cast<double>(mapping.action.size());
  }
  virtual long fitness_cost(const IntertaskMapping& mapping) const {
    long cost = 0;
    for (std::size_t a = 0; a < mapping.action.size(); ++a) cost += action_cost(static_cast<int>(a), mapping.action[a]);
    return cost;
  }

  // A whole population at once, in order; an implementation may spread it over threads, and
  // must give what fitness() gives one mapping at a time.
  virtual std::vector<double> fitness_batch(const std::vector<IntertaskMapping>& mappings) {
    std::vector<double> out;
    out.reserve(mappings.size());
    for (const auto& m : mappings) out.push_back(fitness(m));
    return out;
  }
};

}  // namespace game
