#pragma once
// A mapping problem from files, as `game fitness`, `game evolve` and the Python bindings load
// it: the target task's models bundle and the source task's dataset, checked to fit together.

#include <string>

#include <nlohmann/json.hpp>

#include "data/transition_dataset.h"
#include "fitness/mapped_fitness.h"
#include "models/bank_file.h"

namespace game {

struct MappingProblem {
  LoadedBank models;
  TransitionDataset source;
};

// Throws IoError for a file that does not load, InputError when both files are for one task.
MappingProblem load_mapping_problem(const std::string& models_path, const std::string& source_path);

// The per-(target action, target variable) breakdown of a mapping's fitness, by name:
// [{"action", "variable", "mse", "n"}].
nlohmann::json pairs_json(MappedFitness& fitness, const IntertaskMapping& mapping);

}  // namespace game
