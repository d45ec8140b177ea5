#include "envs/registry.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "envs/keepaway/keepaway_config.h"
#include "envs/keepaway/keepaway_decision_process.h"
#include "envs/keepaway/state_features.h"
#include "envs/mdp_decision_process.h"
#include "envs/mountain_car.h"
#include "util/errors.h"

namespace game {

std::vector<std::string> environment_names() { return {"mc2d", "mc3d", "keepaway-NvM", "keepaway-NvM-LxL"}; }

TaskSpec task_spec(const std::string& name) {
  if (keepaway::is_keepaway_name(name)) return keepaway::keepaway_task_spec(keepaway::parse_keepaway_name(name));
  return make_environment(name)->spec();
}

std::unique_ptr<Environment> make_environment(const std::string& name, const EnvironmentOptions& options) {
  if (name == "mc2d" || name == "mc3d") {
    auto config = name == "mc2d" ? MountainCarConfig::mc2d() : MountainCarConfig::mc3d();
    config.max_steps = options.max_steps;
    return std::make_unique<MountainCar>(config);
  }
  if (keepaway::is_keepaway_name(name)) {
    keepaway::parse_keepaway_name(name);  // a malformed name gets its own message
    throw InputError(fmt::format("{} is a multi-keeper SMDP without the single-agent step interface this command needs", name));
  }
  throw InputError(fmt::format("unknown environment '{}' (known: {})", name, fmt::join(environment_names(), ", ")));
}

std::unique_ptr<DecisionProcess> make_decision_process(const std::string& name, const EnvironmentOptions& options) {
  if (keepaway::is_keepaway_name(name)) return std::make_unique<keepaway::KeepawayDecisionProcess>(keepaway::parse_keepaway_name(name));
  return std::make_unique<MdpDecisionProcess>(make_environment(name, options));
}

}  // namespace game
