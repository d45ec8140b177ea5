#pragma once
// A small real mapping problem for the fitness and search tests: MC3D transition networks
// (one tiny setting) fitted on 5 random MC3D episodes, and 2 random MC2D episodes as D_source,
// episodes capped at 400 steps. Built once per test binary, on first use.

#include "data/collect.h"
#include "envs/registry.h"
#include "models/transition_trainer.h"

namespace game::testing {

struct SmallMountainCarProblem {
  TransitionDataset target_data;
  TransitionDataset source_data;
  TrainedBank bank;

  SmallMountainCarProblem()
      : target_data(collect_random(*make_environment("mc3d", {400}), 5, 1)),
        source_data(collect_random(*make_environment("mc2d", {400}), 2, 2)),
        bank(train_transition_bank(target_data, {tiny_grid(), 0, 0.2, 1})) {}

  static GridSpec tiny_grid() {
    GridSpec grid;
    grid.hidden_layers = {{6}};
    grid.activations = {Activation::Tanh};
    grid.learning_rates = {0.01};
    grid.epochs = {3};
    grid.refit_restarts = 1;
    return grid;
  }
};

inline const SmallMountainCarProblem& small_mountain_car_problem() {
  static const SmallMountainCarProblem problem;
  return problem;
}

}  // namespace game::testing
