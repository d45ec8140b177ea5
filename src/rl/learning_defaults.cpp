#include "rl/learning_defaults.h"

#include "envs/registry.h"

namespace game {

LearningDefaults learning_defaults(const TaskSpec& task) {
  const LearnerDefaults l = task_family(task.name).learner(task);
  LearningDefaults d;
  d.tile_coding = {l.per_variable_tilings ? TileCodingSpec::Layout::PerVariable : TileCodingSpec::Layout::Joint, l.tilings, l.tiles, 0};
  d.sarsa = {l.alpha, l.lambda, l.gamma, l.epsilon, 0.01};
  d.threshold_steps = l.threshold_steps;
  return d;
}

}  // namespace game
