#pragma once
// The learner settings each task uses unless told otherwise, from the literature:
//   mc2d: Sutton & Barto (2018, section 10.1): 8 tilings of 8 x 8, alpha 0.5 (0.5/8 per tile),
//         lambda 0.9, gamma 1, epsilon 0 (zero weights explore optimistically).
//   mc3d: the GAME paper's target learner: 8 tilings, alpha 0.75, lambda 0.99, gamma 1,
//         epsilon 0.01; 8 tiles per variable (the paper does not say; 8 matches MC2D).
// `threshold` is the moving average of steps per episode (window 10) that counts as learned:
// the paper's 1000 for mc3d, 200 for mc2d (where Sutton & Barto's learner settles).

#include <string>

#include "envs/environment.h"
#include "rl/sarsa_lambda.h"
#include "rl/tile_coder.h"

namespace game {

struct LearningDefaults {
  TileCodingSpec tile_coding;
  SarsaSettings sarsa;
  double threshold_steps = 1000;
};

// Throws InputError for a task without defaults.
LearningDefaults learning_defaults(const TaskSpec& task);

}  // namespace game
