#pragma once
// A mapping problem from files, as `game fitness` and `game evolve` load it: the target task's
// models bundle and the source task's dataset, checked to fit together (as the Python bindings
// check the objects they are given).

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

// Throws InputError when the source data and the target models are for one task (by name): the
// mapping is between two tasks. The labels (paths, or what made them) name them in the message.
void check_mapping_pair(const TaskSpec& source, const TaskSpec& target, const std::string& source_label, const std::string& models_label);

// The per-(target action, target variable) breakdown of a mapping's fitness, by name:
// [{"action", "variable", "mse", "n"}].
nlohmann::json pairs_json(MappedFitness& fitness, const IntertaskMapping& mapping);

}  // namespace game
