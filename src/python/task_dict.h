#pragma once
// A task's metadata for Python, {"name", "variables": [(name, low, high)], "actions"}, both ways:
// a dict from Python becomes a TaskSpec only through task_from_json's checks (finite bounds
// low < high, distinct names; a registered name only for exactly that task), as a file's would.

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <nlohmann/json.hpp>

#include "envs/environment.h"
#include "rl/task_json.h"

namespace game::python {

inline pybind11::dict task_dict(const TaskSpec& spec) {
  pybind11::list variables;
  for (const auto& v : spec.state_variables) variables.append(pybind11::make_tuple(v.name, v.low, v.high));
  pybind11::dict d;
  d["name"] = spec.name;
  d["variables"] = variables;
  d["actions"] = spec.actions;
  return d;
}

inline TaskSpec task_from_dict(const pybind11::dict& d) {
  nlohmann::json variables = nlohmann::json::array();
  for (const auto& v : d["variables"].cast<std::vector<std::tuple<std::string, double, double>>>())
    variables.push_back({{"name", std::get<0>(v)}, {"low", std::get<1>(v)}, {"high", std::get<2>(v)}});
  return task_from_json(
      {{"name", d["name"].cast<std::string>()}, {"state_variables", variables}, {"actions", d["actions"].cast<std::vector<std::string>>()}});
}

}  // namespace game::python
