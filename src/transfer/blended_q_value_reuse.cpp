#include "transfer/blended_q_value_reuse.h"

#include <fmt/format.h>

#include "util/errors.h"

namespace game {

std::vector<std::vector<double>> inverse_mse_weights(const std::vector<std::vector<double>>& scores) {
  if (scores.empty() || scores[0].empty()) throw InputError("master blend: no single action scores");
  std::vector<std::vector<double>> weights;
  for (std::size_t a = 0; a < scores.size(); ++a) {
    const auto& row = scores[a];
    if (row.size() != scores[0].size())
      throw InputError(fmt::format("master blend: target action {} has {} scores, target action 0 has {}", a, row.size(), scores[0].size()));
    std::vector<double> w(row.size(), 0.0);
    int exact = 0;
    for (std::size_t b = 0; b < row.size(); ++b) {
      if (!(row[b] >= 0 && row[b] <= 1))
        throw InputError(fmt::format("master blend: score of target action {} -> source action {} is {}, not in [0, 1]", a, b, row[b]));
      exact += row[b] == 1;
    }
    double total = 0;
    for (std::size_t b = 0; b < row.size(); ++b) {
      w[b] = exact ? (row[b] == 1 ? 1.0 : 0.0) : 1.0 / (1.0 - row[b]);
      total += w[b];
    }
    for (double& x : w) x /= total;
    weights.push_back(std::move(w));
  }
  return weights;
}

namespace {

// Q-value reuse wants whole genes; the blend uses only the state side, so any action genes do.
IntertaskMapping state_only(const std::vector<int>& state_genes, const TaskSpec& target_task) {
  return {state_genes, std::vector<int>(static_cast<std::size_t>(target_task.num_actions()), 0)};
}

}  // namespace

BlendedQValueReuse::BlendedQValueReuse(std::shared_ptr<const SarsaLambda> source, const TaskSpec& source_task, const TaskSpec& target_task,
                                       const std::vector<int>& state_genes, std::vector<std::vector<double>> weights)
    : reuse_(std::move(source), source_task, target_task, state_only(state_genes, target_task)), weights_(std::move(weights)) {
  if (weights_.size() != static_cast<std::size_t>(target_task.num_actions()))
    throw InputError(fmt::format("master blend: {} rows of weights for {} target actions", weights_.size(), target_task.num_actions()));
  for (std::size_t a = 0; a < weights_.size(); ++a)
    if (weights_[a].size() != static_cast<std::size_t>(source_task.num_actions()))
      throw InputError(
          fmt::format("master blend: target action {} has {} weights for {} source actions", a, weights_[a].size(), source_task.num_actions()));
}

void BlendedQValueReuse::operator()(const double* target_scaled, double* out) const {
  std::vector<double> q(static_cast<std::size_t>(reuse_.source_actions()));
  reuse_.source_values(target_scaled, q.data());
  for (std::size_t a = 0; a < weights_.size(); ++a) {
    out[a] = 0;
    for (std::size_t b = 0; b < q.size(); ++b) out[a] += weights_[a][b] * q[b];
  }
}

QPrior BlendedQValueReuse::as_prior(std::shared_ptr<const BlendedQValueReuse> blend) {
  return [blend](const double* scaled, double* out) { (*blend)(scaled, out); };
}

}  // namespace game
