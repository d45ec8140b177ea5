#include "envs/environment.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace game {

int TaskSpec::action_index(const std::string& action_name) const {
  for (std::size_t i = 0; i < actions.size(); ++i)
    if (actions[i] == action_name) return static_cast<int>(i);
  return -1;
}

bool TaskSpec::operator==(const TaskSpec& other) const { return difference(other).empty(); }

std::string TaskSpec::difference(const TaskSpec& other) const {
  if (name != other.name) return fmt::format("task '{}' vs '{}'", name, other.name);
  if (state_variables.size() != other.state_variables.size())
    return fmt::format("{} state variables vs {}", state_variables.size(), other.state_variables.size());
  for (std::size_t j = 0; j < state_variables.size(); ++j) {
    const auto& a = state_variables[j];
    const auto& b = other.state_variables[j];
    if (a.name != b.name) return fmt::format("state variable {} is '{}' vs '{}'", j, a.name, b.name);
    if (a.low != b.low || a.high != b.high)
      return fmt::format("variable '{}' bounds [{:.17g}, {:.17g}] vs [{:.17g}, {:.17g}]", a.name, a.low, a.high, b.low, b.high);
  }
  if (actions != other.actions) return fmt::format("actions [{}] vs [{}]", fmt::join(actions, ", "), fmt::join(other.actions, ", "));
  return "";
}

}  // namespace game
