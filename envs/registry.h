#pragma once
// Environments by name, as the CLI and config files spell them ("mc2d", "mc3d",
// "keepaway-3v2", ...), through the registered task families (envs/task_family.h). Every task
// is a decision process; tasks with one decider a step also have the single-agent step
// interface (make_environment), which the others refuse with a message that says so.

#include <memory>
#include <string>
#include <vector>

#include "envs/decision_process.h"
#include "envs/environment.h"
#include "envs/task_family.h"

namespace game {

// The family `name` belongs to; throws InputError naming the unknown name and the known ones.
const TaskFamily& task_family(const std::string& name);
// The same, or nullptr for a name no family knows.
const TaskFamily* find_task_family(const std::string& name);

// Whether `name` is a semi-MDP whose several deciders act in simulated time (the CLI's
// team commands run it); throws InputError for an unknown name.
bool is_smdp_task(const std::string& name);

// Throws InputError for an unknown name or a task without the single-agent step interface.
std::unique_ptr<Environment> make_environment(const std::string& name, const EnvironmentOptions& options = {});

// Any registered task as a decision process. Throws InputError for an unknown name.
std::unique_ptr<DecisionProcess> make_decision_process(const std::string& name, const EnvironmentOptions& options = {});

// Every registered family: GAME_TASK_FAMILIES' order, then any registered.
std::vector<const TaskFamily*> task_families();
// Adds a family from outside the library (a test's toy, a plug-in), before any task is made;
// a family answering to a name another already answers to is a ProgrammingError.
void register_task_family(std::unique_ptr<TaskFamily> family);

// The names for help texts: "mc2d", "mc3d", "keepaway-NvM", "keepaway-NvM-LxL".
std::vector<std::string> environment_names();

// The state variables and actions of any named task; throws InputError for an unknown name.
TaskSpec task_spec(const std::string& name);

}  // namespace game
