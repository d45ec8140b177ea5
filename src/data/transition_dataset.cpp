#include "data/transition_dataset.h"

#include <cmath>

#include <fmt/format.h>

#include "util/errors.h"

namespace game {

void TransitionDataset::add(const std::vector<double>& state, int action, double reward, const std::vector<double>& next_state, bool terminal,
                            std::int64_t duration) {
  for (double v : state) states.push_back(static_cast<float>(v));
  for (double v : next_state) next_states.push_back(static_cast<float>(v));
  actions.push_back(action);
  rewards.push_back(static_cast<float>(reward));
  terminated.push_back(terminal ? 1 : 0);
  durations.push_back(duration);
}

std::vector<long> TransitionDataset::action_counts() const {
  std::vector<long> counts(static_cast<std::size_t>(task.num_actions()), 0);
  for (auto a : actions)
    if (a >= 0 && a < task.num_actions()) ++counts[static_cast<std::size_t>(a)];
  return counts;
}

void TransitionDataset::validate(const std::string& origin) const {
  const std::size_t n = size();
  const auto m = static_cast<std::size_t>(num_state_variables());
  if (m == 0) throw IoError(fmt::format("{}: meta: the task has no state variables", origin));
  if (task.num_actions() == 0) throw IoError(fmt::format("{}: meta: the task has no actions", origin));
  auto check_size = [&](const char* field, std::size_t size, std::size_t expected) {
    if (size != expected) throw IoError(fmt::format("{}: {} has {} values, expected {}", origin, field, size, expected));
  };
  check_size("states", states.size(), n * m);
  check_size("next_states", next_states.size(), n * m);
  check_size("rewards", rewards.size(), n);
  check_size("terminated", terminated.size(), n);
  check_size("durations", durations.size(), n);
  for (std::size_t i = 0; i < n; ++i) {
    if (actions[i] < 0 || actions[i] >= task.num_actions())
      throw IoError(fmt::format("{}: actions[{}] = {} is out of range 0..{}", origin, i, actions[i], task.num_actions() - 1));
    if (durations[i] < 1 || durations[i] > kMaxDuration)  // a base step count summed over a dataset must not overflow
      throw IoError(fmt::format("{}: durations[{}] = {} (refused: a transition lasts 1 to {} steps)", origin, i, durations[i], kMaxDuration));
    if (!std::isfinite(rewards[i])) throw IoError(fmt::format("{}: rewards[{}] is {} (refused)", origin, i, rewards[i]));
    for (std::size_t j = 0; j < m; ++j) {
      const auto& variable = task.state_variables[j];
      const auto& name = variable.name;
      if (!std::isfinite(states[i * m + j]))
        throw IoError(fmt::format("{}: states[{}] {} is {} (refused: no NaN or infinite values)", origin, i, name, states[i * m + j]));
      if (!std::isfinite(next_states[i * m + j]))
        throw IoError(fmt::format("{}: next_states[{}] {} is {} (refused: no NaN or infinite values)", origin, i, name, next_states[i * m + j]));
      // Far outside the task's declared bounds (more than their width beyond one) is not data
      // of that task: a wrong task in the meta, or edited values.
      const double width = variable.high - variable.low;
      for (const auto& [field, value] : {std::pair<const char*, float>{"states", states[i * m + j]}, {"next_states", next_states[i * m + j]}})
        if (value < variable.low - width || value > variable.high + width)
          throw IoError(fmt::format("{}: {}[{}] {} is {}, far outside the task's bounds [{}, {}] (refused: another task's data, or edited)", origin,
                                    field, i, name, value, variable.low, variable.high));
    }
  }
}

}  // namespace game
