#include "rl/learning_defaults.h"

#include <fmt/format.h>

#include "util/errors.h"

namespace game {

LearningDefaults learning_defaults(const TaskSpec& task) {
  LearningDefaults d;
  const auto variables = static_cast<std::size_t>(task.num_state_variables());
  if (task.name == "mc2d") {
    d.tile_coding = {TileCodingSpec::Layout::Joint, 8, std::vector<int>(variables, 8), 0};
    d.sarsa = {0.5, 0.9, 1.0, 0.0, 0.01};
    d.threshold_steps = 200;
    return d;
  }
  if (task.name == "mc3d") {
    d.tile_coding = {TileCodingSpec::Layout::Joint, 8, std::vector<int>(variables, 8), 0};
    d.sarsa = {0.75, 0.99, 1.0, 0.01, 0.01};
    d.threshold_steps = 1000;
    return d;
  }
  throw InputError(fmt::format("no learning defaults for environment '{}'", task.name));
}

}  // namespace game
