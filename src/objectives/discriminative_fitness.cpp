#include "objectives/discriminative_fitness.h"

namespace game {

double DiscriminativeFitness::action_score(const std::vector<int>& state, int target_action, int source_action) {
  const int v = paper_.space().target_actions;
  if (v < 2) return paper_.action_score(state, target_action, source_action);
  double others = 0;
  for (int a = 0; a < v; ++a)
    if (a != target_action) others += paper_.action_score(state, a, source_action);
  return paper_.action_score(state, target_action, source_action) - others / static_cast<double>(v - 1);
}

}  // namespace game
