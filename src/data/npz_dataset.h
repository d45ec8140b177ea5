#pragma once
// A dataset from an .npz of its arrays, as `game data import` reads one: the arrays states,
// actions, next_states (required), rewards and terminated (optional), by those names, each an
// .npy read strictly (data/npy_file.h) and checked as Python's Dataset.from_arrays checks its
// arrays (data/dataset_arrays.h). Another name in the archive is refused with the known ones.

#include <string>

#include "data/transition_dataset.h"

namespace game {

// `bytes`: the archive's content; `path` names it in messages. Throws IoError (the archive) or
// InputError (the arrays).
TransitionDataset dataset_from_npz(const TaskSpec& task, const std::string& bytes, const std::string& path);

}  // namespace game
