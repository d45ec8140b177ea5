#pragma once
// A dataset from arrays someone made of their own task's transitions: Python's
// gamerl.Dataset.from_arrays and `game data import --arrays FILE.npz` both come here, so both
// refuse the same input with the same one-line message (InputError naming the origin, the
// array, the row and the value). Plain C++ over raw bytes: an array is its NumPy type string,
// its shape and its C-order data, which need not be aligned (inside an .npz they seldom are).
//
//   states [N, m], next_states [N, m]: '<f4' or '<f8', finite, inside the task's bounds (at the
//       array's precision: a float32 -1.2 is inside [-1.2, ...]), since the bounds scale every
//       variable to [0, 1] for the networks and the fitness;
//   actions [N]: '<i8', 0 .. v - 1;  rewards [N] (optional, default 0): '<f4' or '<f8', finite;
//   terminated [N] (optional, default false): '|b1', each byte 0 or 1.
// N >= 1. Stored as the .pt format stores them (float32 states and rewards), every duration 1,
// collection "arrays", seed 0, episodes 0 (the caller sets what it knows).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "data/transition_dataset.h"

namespace game {

struct ArrayView {
  std::string dtype;  // NumPy's type string: '<f4', '<f8', '<i8', '|b1', or whatever was given
  std::vector<std::int64_t> shape;
  const void* data = nullptr;  // shape's product x the type's size bytes, C order
};

struct TransitionArrays {
  ArrayView states, actions, next_states;
  std::optional<ArrayView> rewards, terminated;
};

TransitionDataset dataset_from_arrays(const TaskSpec& task, const TransitionArrays& arrays, const std::string& origin);

}  // namespace game
