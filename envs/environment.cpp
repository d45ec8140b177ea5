#include "envs/environment.h"

namespace game {

int TaskSpec::action_index(const std::string& action_name) const {
  for (std::size_t i = 0; i < actions.size(); ++i)
    if (actions[i] == action_name) return static_cast<int>(i);
  return -1;
}

bool TaskSpec::operator==(const TaskSpec& other) const {
  if (name != other.name || actions != other.actions || state_variables.size() != other.state_variables.size()) return false;
  for (std::size_t j = 0; j < state_variables.size(); ++j) {
    const auto& a = state_variables[j];
    const auto& b = other.state_variables[j];
    if (a.name != b.name || a.low != b.low || a.high != b.high) return false;
  }
  return true;
}

}  // namespace game
