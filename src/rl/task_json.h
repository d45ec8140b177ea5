#pragma once
// TaskSpec <-> JSON: {"name", "state_variables": [{"name", "low", "high"}], "actions": [...]},
// the form `game env info` prints and every file's metadata carries.

#include <nlohmann/json.hpp>

#include "envs/environment.h"

namespace game {

nlohmann::json task_to_json(const TaskSpec& task);
// Throws nlohmann::json::exception on a missing or mistyped field, InputError for a task no
// learner can use (no name, variables or actions; bounds not finite low < high; two variables
// of one name) or one that names a registered task but differs from it.
TaskSpec task_from_json(const nlohmann::json& j);

// The metadata every file of ours carries: {"format", "version", "env", "state_variables",
// "actions"} (plus whatever the caller adds).
nlohmann::json file_meta(const TaskSpec& task, const std::string& format, int version);
// Checks format and version (IoError naming `path`) and returns the task.
// Reads versions `oldest` .. `version` (default: only `version`).
TaskSpec task_from_file_meta(const nlohmann::json& meta, const std::string& format, int version, const std::string& path, int oldest = 0);

}  // namespace game
