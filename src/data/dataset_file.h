#pragma once
// The dataset file: torch::pickle_save of a dict
//   {states [N, m] float32, actions [N] int64, rewards [N] float32, next_states [N, m] float32,
//    terminated [N] bool, meta: JSON string}
// with meta = {"format": "game.transitions", "version": 1, "env", "state_variables": [{name,
// low, high}], "actions": [names], "seed", "collection", "episodes"}; values in raw units.
// Python reads it with plain `torch.load(path)`.

#include <string>

#include "data/transition_dataset.h"

namespace game {

inline constexpr int kDatasetFormatVersion = 1;

// Validates, then writes atomically.
void save_dataset(const std::string& path, const TransitionDataset& data);

// Throws IoError naming the file and the field at fault (missing key, wrong dtype or shape,
// unknown version, NaN or infinite values, actions out of range).
TransitionDataset load_dataset(const std::string& path);

}  // namespace game
