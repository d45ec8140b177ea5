#include "objectives/transferred_value_score.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "util/errors.h"
#include "util/random.h"

namespace game {

TransferredValueScore::TransferredValueScore(MappingSpace space, const TransitionDataset& target, MappingValues values, double gamma,
                                             std::size_t max_tuples, std::uint64_t seed)
    : MappingObjective(space, "transferred-value"), values_(std::move(values)), m_(target.num_state_variables()), v_(target.task.num_actions()) {
  if (target.size() == 0) throw InputError(fmt::format("transferred-value score: the target dataset ({}) has no tuples", target.task.name));
  if (!(gamma >= 0 && gamma <= 1)) throw InputError(fmt::format("transferred-value score: gamma must be in [0, 1], got {}", gamma));
  std::vector<std::size_t> rows(target.size());
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = i;
  if (max_tuples > 0 && rows.size() > max_tuples) {
    // A partial Fisher-Yates shuffle picks the sample; kept in row order.
    Rng rng(seed);
    for (std::size_t i = 0; i < max_tuples; ++i) std::swap(rows[i], rows[i + rng.below(rows.size() - i)]);
    rows.resize(max_tuples);
    std::sort(rows.begin(), rows.end());
  }
  for (std::size_t row : rows) {
    for (int j = 0; j < m_; ++j) {
      states_.push_back(target.task.scale(j, target.state(row, j)));
      next_states_.push_back(target.task.scale(j, target.next_state(row, j)));
    }
    actions_.push_back(static_cast<int>(target.actions[row]));
    rewards_.push_back(target.rewards[row]);
    const double tau = target.durations.empty() ? 1.0 : static_cast<double>(target.durations[row]);
    discounts_.push_back(target.terminated[row] ? 0.0 : std::pow(gamma, tau));
  }
}

double TransferredValueScore::mean_squared_residual(const IntertaskMapping& mapping) const {
  const QPrior q = values_(mapping);
  std::vector<double> now(static_cast<std::size_t>(v_)), next(static_cast<std::size_t>(v_));
  double sum = 0;
  for (std::size_t i = 0; i < rewards_.size(); ++i) {
    q(&states_[i * static_cast<std::size_t>(m_)], now.data());
    double target = rewards_[i];
    if (discounts_[i] > 0) {
      q(&next_states_[i * static_cast<std::size_t>(m_)], next.data());
      target += discounts_[i] * *std::max_element(next.begin(), next.end());
    }
    const double delta = target - now[static_cast<std::size_t>(actions_[i])];
    sum += delta * delta;
  }
  return sum / static_cast<double>(rewards_.size());
}

}  // namespace game
