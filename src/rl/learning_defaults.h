#pragma once
// The learner settings each task uses unless told otherwise: its family's learner defaults
// (envs/task_family.h; where each task's come from is written beside it, e.g.
// envs/mountain_car_family.cpp) as tile-coding and Sarsa(lambda) settings. `threshold_steps` is
// the moving average of steps per episode (window 10) that counts as learned (0 where the
// task's experiment measures learning otherwise).

#include "envs/environment.h"
#include "rl/sarsa_lambda.h"
#include "rl/tile_coder.h"

namespace game {

struct LearningDefaults {
  TileCodingSpec tile_coding;
  SarsaSettings sarsa;
  double threshold_steps = 1000;
};

// Throws InputError for a task no registered family knows.
LearningDefaults learning_defaults(const TaskSpec& task);

}  // namespace game
