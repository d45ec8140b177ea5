#include "rl/task_json.h"

#include <fmt/format.h>

#include "util/errors.h"

namespace game {

nlohmann::json task_to_json(const TaskSpec& task) {
  nlohmann::json variables = nlohmann::json::array();
  for (const auto& v : task.state_variables) variables.push_back({{"name", v.name}, {"low", v.low}, {"high", v.high}});
  return {{"name", task.name}, {"state_variables", variables}, {"actions", task.actions}};
}

TaskSpec task_from_json(const nlohmann::json& j) {
  TaskSpec task;
  task.name = j.at("name").get<std::string>();
  for (const auto& v : j.at("state_variables"))
    task.state_variables.push_back({v.at("name").get<std::string>(), v.at("low").get<double>(), v.at("high").get<double>()});
  task.actions = j.at("actions").get<std::vector<std::string>>();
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
  const int found = meta.at("version").get<int>();
  if (oldest <= 0) oldest = version;
  if (found < oldest || found > version)
    throw IoError(oldest == version ? fmt::format("{}: meta.version {} is not supported (this build reads {})", path, found, version)
                                    : fmt::format("{}: meta.version {} is not supported (this build reads {} to {})", path, found, oldest, version));
  nlohmann::json task = meta;
  task["name"] = meta.at("env");
  return task_from_json(task);
}

}  // namespace game
