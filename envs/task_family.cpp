#include "envs/task_family.h"

namespace game {

std::unique_ptr<Environment> TaskFamily::environment(const std::string&, const EnvironmentOptions&) const { return nullptr; }

}  // namespace game
