#pragma once
// Transfer by Q-value reuse (Taylor, Stone & Liu 2007): the target agent acts on
//   Q(s, a) = Q_target(s, a) + sum_k Q_source(pi_k(s), action[a])
// with the source agent frozen and Q_target learned by Sarsa(lambda) from zero weights.
// pi_k builds the k-th source state from a target state: each source variable takes the k-th
// target variable mapped to it (cycling through shorter lists), and a source variable that no
// target variable maps to takes the middle of its bounds (scaled 0.5); k = 1..K, K the largest
// number of target variables mapped to one source variable. For the hand-coded Mountain Car
// mapping (x, y -> x; x_dot, y_dot -> x_dot) this is Q_src(x, x_dot) + Q_src(y, y_dot).

#include <memory>
#include <vector>

#include "mapping/intertask_mapping.h"
#include "rl/sarsa_lambda.h"

namespace game {

class QValueReuse {
 public:
  // Throws InputError if the mapping does not fit the two tasks.
  QValueReuse(std::shared_ptr<const SarsaLambda> source, const TaskSpec& source_task, const TaskSpec& target_task, IntertaskMapping mapping);

  // The reused values for every target action at a scaled target state.
  void operator()(const double* target_scaled, double* out) const;
  // sum_k Q_source(pi_k(s), b) for every source action b (the action genes play no part): what
  // operator() picks from by action[a], and what a blend over source actions weights.
  void source_values(const double* target_scaled, double* out) const;
  int source_actions() const { return source_actions_; }
  // The k-th source state (scaled), 0 <= k < copies().
  std::vector<double> source_state(const double* target_scaled, int k) const;
  // The same into state[0 .. source variables), without allocating.
  void fill_source_state(const double* target_scaled, int k, double* state) const;
  int copies() const { return copies_; }

  // A QPrior for SarsaLambda::set_prior (holds a shared copy of this object).
  static QPrior as_prior(std::shared_ptr<const QValueReuse> reuse);

 private:
  std::shared_ptr<const SarsaLambda> source_;
  IntertaskMapping mapping_;
  std::vector<std::vector<int>> preimage_;  // source variable -> target variables mapped to it
  int copies_ = 1;
  int source_actions_ = 0;
};

}  // namespace game
