#pragma once
// Environments by name, as the CLI and config files spell them ("mc2d", "mc3d",
// "keepaway-3v2", ...). Mountain Car tasks step through the Environment interface; Keepaway
// tasks are multi-keeper SMDPs (envs/keepaway/keepaway_smdp.h), so make_environment refuses
// them with a message that says so, and task_spec() describes every task.

#include <memory>
#include <string>
#include <vector>

#include "envs/decision_process.h"
#include "envs/environment.h"

namespace game {

struct EnvironmentOptions {
  int max_steps = 5000;  // episode cap for step-based tasks
};

// Throws InputError naming the unknown name and the known ones.
std::unique_ptr<Environment> make_environment(const std::string& name, const EnvironmentOptions& options = {});

// Any registered task as a decision process (Mountain Car: one decider, a decision a step;
// Keepaway: the keepers, a decision with the ball). Throws InputError for an unknown name.
std::unique_ptr<DecisionProcess> make_decision_process(const std::string& name, const EnvironmentOptions& options = {});

// The names for help texts: "mc2d", "mc3d", "keepaway-NvM", "keepaway-NvM-LxL".
std::vector<std::string> environment_names();

// The state variables and actions of any named task; throws InputError for an unknown name.
TaskSpec task_spec(const std::string& name);

}  // namespace game
