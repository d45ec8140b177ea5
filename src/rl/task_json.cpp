#include "rl/task_json.h"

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

}  // namespace game
