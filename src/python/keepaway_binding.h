#pragma once
// Keepaway's class in the _envs module (keepaway_binding.cpp), for gamerl/keepaway.py.

#include <pybind11/pybind11.h>

namespace game::python {

void bind_keepaway(pybind11::module_& m);

}  // namespace game::python
