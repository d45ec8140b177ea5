#pragma once
// TaskSpec <-> JSON: {"name", "state_variables": [{"name", "low", "high"}], "actions": [...]},
// the form `game env info` prints and every file's metadata carries.

#include <nlohmann/json.hpp>

#include "envs/environment.h"

namespace game {

nlohmann::json task_to_json(const TaskSpec& task);
// Throws nlohmann::json::exception on a missing or mistyped field.
TaskSpec task_from_json(const nlohmann::json& j);

}  // namespace game
