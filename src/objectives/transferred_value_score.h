#pragma once
// The transferred-value score of a mapping: how nearly the values it transfers into the target
// (transfer/transferred_values.h) satisfy the target's Bellman equation on the target's own
// data D_target, before any target learning. For each tuple (s, a, r, s', done, tau):
//   delta = r + gamma^tau * max_a' Q_T(s', a') * (1 - done) - Q_T(s, a)
// (the greedy a': D_target's random policy says nothing of the next action), and the score is
// -mean(delta^2): higher is better, 0 a value function the data cannot fault. At most
// `max_tuples` rows take part, a seeded sample in row order when D_target holds more.

#include <cstdint>
#include <functional>
#include <vector>

#include "data/transition_dataset.h"
#include "objectives/mapping_objective.h"
#include "rl/sarsa_lambda.h"

namespace game {

// The transferred values of a mapping (TransferredValues::values, or a test's function).
using MappingValues = std::function<QPrior(const IntertaskMapping&)>;

class TransferredValueScore final : public MappingObjective {
 public:
  // Throws InputError for an empty dataset or a gamma outside [0, 1].
  TransferredValueScore(MappingSpace space, const TransitionDataset& target, MappingValues values, double gamma, std::size_t max_tuples = 5000,
                        std::uint64_t seed = 0);

  double score(const IntertaskMapping& mapping) const override { return -mean_squared_residual(mapping); }
  long cost_per_mapping() const override { return 2 * static_cast<long>(rewards_.size()); }
  double mean_squared_residual(const IntertaskMapping& mapping) const;
  std::size_t tuples() const { return rewards_.size(); }

 private:
  MappingValues values_;
  int m_ = 0, v_ = 0;
  std::vector<double> states_, next_states_;  // [N x m], scaled
  std::vector<int> actions_;
  std::vector<double> rewards_, discounts_;  // discount: gamma^tau, 0 at termination
};

}  // namespace game
