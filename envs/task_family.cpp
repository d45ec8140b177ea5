#include "envs/task_family.h"

namespace game {

std::unique_ptr<Environment> TaskFamily::environment(const std::string&, const EnvironmentOptions&) const { return nullptr; }

std::function<bool(const double*)> TaskFamily::terminal_test(const TaskSpec&) const { return {}; }

}  // namespace game
