#pragma once
// A task's metadata for Python: {"name", "variables": [(name, low, high)], "actions"}.

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "envs/environment.h"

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

}  // namespace game::python
