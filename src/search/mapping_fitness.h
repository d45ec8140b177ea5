#pragma once
// What a searcher knows of the offline evaluation: the sizes of the mapping space and one
// number per (state genes, target action, source action). Tests plug toy fitnesses in here;
// the real one (src/fitness/mapped_fitness.h) runs the target task's transition networks.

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

  // The fitness of a full mapping: the mean of 1 - MSE over all v x m networks, which is the
  // mean of its action genes' scores (each target action has m networks).
  double fitness(const IntertaskMapping& mapping) {
    double sum = 0;
    for (std::size_t a = 0; a < mapping.action.size(); ++a) sum += action_score(mapping.state, static_cast<int>(a), mapping.action[a]);
    return sum / static_cast<double>(mapping.action.size());
  }
};

}  // namespace game
