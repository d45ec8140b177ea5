#include "rl/task_json.h"

#include <cmath>
#include <set>

#include <fmt/format.h>

#include "envs/registry.h"
#include "util/errors.h"
#include "util/json_integer.h"

namespace game {

nlohmann::json task_to_json(const TaskSpec& task) {
  nlohmann::json variables = nlohmann::json::array();
  for (const auto& v : task.state_variables) variables.push_back({{"name", v.name}, {"low", v.low}, {"high", v.high}});
  return {{"name", task.name}, {"state_variables", variables}, {"actions", task.actions}};
}

namespace {

// A task as a file describes it must be one a learner can use: named, with variables of finite
// bounds low < high (scaling divides by high - low) and distinct names, and actions; and where
// it names a registered task, exactly that task (a file claiming "mc3d" with other variables
// would be read as Mountain Car 3D). A name no family knows is a user's own task.
void check_task(const TaskSpec& task) {
  if (task.name.empty()) throw InputError("the task has no name ('env' is empty)");
  if (task.state_variables.empty()) throw InputError(fmt::format("task '{}' has no state variables", task.name));
  if (task.actions.empty()) throw InputError(fmt::format("task '{}' has no actions", task.name));
  std::set<std::string> names;
  for (const auto& v : task.state_variables) {
    if (!std::isfinite(v.low) || !std::isfinite(v.high) || !(v.low < v.high))
      throw InputError(fmt::format("task '{}': variable '{}' has bounds [{}, {}], which need finite low < high", task.name, v.name, v.low, v.high));
    if (!names.insert(v.name).second) throw InputError(fmt::format("task '{}': two state variables are named '{}'", task.name, v.name));
  }
  if (std::set<std::string>(task.actions.begin(), task.actions.end()).size() != task.actions.size())
    throw InputError(fmt::format("task '{}': two actions have one name", task.name));
  if (find_task_family(task.name) == nullptr) return;
  const TaskSpec registered = task_spec(task.name);
  const std::string difference = task.difference(registered);
  if (!difference.empty())
    throw InputError(fmt::format("it names task '{}' but is not that task ({}, here vs registered)", task.name, difference));
}

}  // namespace

TaskSpec task_from_json(const nlohmann::json& j) {
  TaskSpec task;
  task.name = j.at("name").get<std::string>();
  for (const auto& v : j.at("state_variables"))
    task.state_variables.push_back({v.at("name").get<std::string>(), v.at("low").get<double>(), v.at("high").get<double>()});
  task.actions = j.at("actions").get<std::vector<std::string>>();
  check_task(task);
  return task;
}

nlohmann::json file_meta(const TaskSpec& task, const std::string& format, int version) {
  nlohmann::json meta = task_to_json(task);
  meta["env"] = meta["name"];
  meta.erase("name");
  meta["format"] = format;
  meta["version"] = version;
  return meta;
}

TaskSpec task_from_file_meta(const nlohmann::json& meta, const std::string& format, int version, const std::string& path, int oldest) {
  if (meta.value("format", "") != format) throw IoError(fmt::format("{}: meta.format is not '{}'", path, format));
  const int found = json_integer<int>(meta.at("version"), "meta.version");
  if (oldest <= 0) oldest = version;
  if (found < oldest || found > version)
    throw IoError(oldest == version ? fmt::format("{}: meta.version {} is not supported (this build reads {})", path, found, version)
                                    : fmt::format("{}: meta.version {} is not supported (this build reads {} to {})", path, found, oldest, version));
  if (!meta.contains("env") || !meta.at("env").is_string()) throw IoError(fmt::format("{}: meta.env does not name a task", path));
  nlohmann::json task = meta;
  task["name"] = meta.at("env");
  return task_from_json(task);
}

}  // namespace game
