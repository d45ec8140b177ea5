#pragma once
// The learner settings each task uses unless told otherwise, from the literature:
//   mc2d: Sutton & Barto (2018, section 10.1): 8 tilings of 8 x 8, alpha 0.5 (0.5/8 per tile),
//         lambda 0.9, gamma 1, epsilon 0 (zero weights explore optimistically).
//   mc3d: the GAME paper's target learner: 8 tilings, alpha 0.75, lambda 0.99, gamma 1,
//         epsilon 0.01; 8 tiles per variable (the paper does not say; 8 matches MC2D).
//   keepaway-NvM: Stone, Sutton & Kuhlmann (2005) and the GAME paper: 32 one-dimensional
//         tilings per variable, alpha 0.1 (over all active tiles: alpha / (32 x variables)
//         per tile, as the keepaway framework's learner divides it; alpha / 32 per tile would
//         move Q by alpha x variables x delta, past the target), lambda 0, gamma 1, epsilon
//         0.01. Tile widths as the framework sets them (keepaway::framework_tile_widths: 2-4 m
//         for distances, 10 degrees for angles): each variable gets round(range / width) tiles
//         over its bounds, so the widths we use are within half a tile of the framework's over
//         the range (1.96 m for its 2 m on 25 x 25 m).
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

// Tiles per variable for a Keepaway task (variables named min_ang... are angles).
std::vector<int> keepaway_tiles(const TaskSpec& task);

// Throws InputError for a task without defaults.
LearningDefaults learning_defaults(const TaskSpec& task);

}  // namespace game
