#pragma once
// The torch view of a dataset: scaled states (min-max by the task's bounds, float32), the
// form networks and fitness consume.

#include <torch/types.h>

#include "data/transition_dataset.h"

namespace game {

struct ScaledTransitions {
  torch::Tensor states;       // [N, m] float32, scaled to [0, 1] by the task's bounds
  torch::Tensor next_states;  // [N, m] float32, scaled
  torch::Tensor actions;      // [N] int64
};

ScaledTransitions scaled_transitions(const TransitionDataset& data);

}  // namespace game
