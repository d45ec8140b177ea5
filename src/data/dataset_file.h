#pragma once
// The dataset file: a torch pickle (data/plain_pickle.h: no TorchScript type tags) of a dict
//   {states [N, m] float32, actions [N] int64, rewards [N] float32, next_states [N, m] float32,
//    terminated [N] bool, durations [N] int64, meta: JSON string}
// with meta = {"format": "game.transitions", "version": 2, "env", "state_variables": [{name,
// low, high}], "actions": [names], "seed", "collection", "episodes", "transition"}; values in raw
// units. Version 1 files (no durations, no transition) still load, every duration 1.
// Python reads it as data with `torch.load(path, weights_only=True)`: no pickle code runs.

#include <string>

#include "data/transition_dataset.h"

namespace game {

inline constexpr int kDatasetFormatVersion = 2;
inline constexpr int kOldestDatasetFormatVersion = 1;

// Validates, then writes atomically.
void save_dataset(const std::string& path, const TransitionDataset& data);

// Throws IoError naming the file and the field at fault (missing key, wrong dtype or shape,
// unknown version, NaN or infinite values, actions out of range).
TransitionDataset load_dataset(const std::string& path);

}  // namespace game
