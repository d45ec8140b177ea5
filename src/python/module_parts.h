#pragma once
// The parts of the gamerl._mapping module, each bound by its own file: datasets, models bundles.

#include <pybind11/pybind11.h>

namespace game::python {

void bind_datasets(pybind11::module_& m);  // dataset_bindings.cpp: Dataset
void bind_models(pybind11::module_& m);    // models_bindings.cpp: ModelBundle, train, load

}  // namespace game::python
