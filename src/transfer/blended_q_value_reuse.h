#pragma once
// MASTER's transfer agent (Taylor, Kuhlmann & Stone 2008; the GAME authors' MASTER runs): Q-value
// reuse through MASTER's best state mapping, where each target action reuses not one source
// action but a blend of all of them,
//   Q(s, a) = Q_target(s, a) + sum_b w[a][b] sum_k Q_source(pi_k(s), b),
// pi_k as in Q-value reuse (q_value_reuse.h). The weights come from the single action mapping
// scores of that state mapping: score[a][b] is the mean over target variables of 1 - MSE, so
// 1 - score[a][b] is the mapping's MSE and w[a][b] = (1 / MSE[a][b]) / sum_b' (1 / MSE[a][b']),
// normalised per target action. A source action that predicts a target action's transitions
// well dominates its blend; where the scores are alike, so are the weights.

#include <memory>
#include <vector>

#include "transfer/q_value_reuse.h"

namespace game {

// The 1/MSE weights of `scores` ([target action][source action], each in [0, 1]), rows summing
// to 1. A row with zero-MSE entries gives them equal weight and the rest none (the limit of
// 1/MSE). Throws InputError for an empty or ragged table or a score outside [0, 1].
std::vector<std::vector<double>> inverse_mse_weights(const std::vector<std::vector<double>>& scores);

class BlendedQValueReuse {
 public:
  // `weights`: [target action][source action], as from inverse_mse_weights. Throws InputError
  // if the state genes or the weights do not fit the two tasks.
  BlendedQValueReuse(std::shared_ptr<const SarsaLambda> source, const TaskSpec& source_task, const TaskSpec& target_task,
                     const std::vector<int>& state_genes, std::vector<std::vector<double>> weights);

  // The blended values for every target action at a scaled target state.
  void operator()(const double* target_scaled, double* out) const;
  const std::vector<std::vector<double>>& weights() const { return weights_; }

  static QPrior as_prior(std::shared_ptr<const BlendedQValueReuse> blend);

 private:
  QValueReuse reuse_;  // the state side of the reuse; its action genes are not used
  std::vector<std::vector<double>> weights_;
};

}  // namespace game
