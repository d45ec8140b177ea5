#pragma once
// JSON between C++ and Python through its text (the dicts are small next to the work that made
// them): results out as Python objects, settings and grids in as nlohmann::json.

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

namespace game::python {

inline pybind11::object to_python(const nlohmann::json& j) { return pybind11::module_::import("json").attr("loads")(j.dump()); }

// allow_nan=False: NaN and inf are no JSON (Python's dumps would write them, nlohmann refuse them).
inline nlohmann::json from_python(const pybind11::object& o) {
  return nlohmann::json::parse(pybind11::module_::import("json").attr("dumps")(o, pybind11::arg("allow_nan") = false).cast<std::string>());
}

}  // namespace game::python
