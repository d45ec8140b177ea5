#pragma once
// What the Python objects gamerl.Dataset and gamerl.ModelBundle hold: an immutable dataset or
// models bundle, shared (not copied) with every mapping problem made from it, and where it came
// from (a path, or what made it) for messages and the records a search writes.

#include <memory>
#include <string>

#include "data/transition_dataset.h"
#include "models/bank_file.h"

namespace game::python {

struct DatasetHandle {
  std::shared_ptr<const TransitionDataset> data;
  std::string origin;
};

struct BundleHandle {
  std::shared_ptr<const LoadedBank> models;
  std::string origin;
};

}  // namespace game::python
