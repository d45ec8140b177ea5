#include "rl/learning_defaults.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "envs/keepaway/keepaway_config.h"
#include "envs/keepaway/state_features.h"
#include "util/errors.h"

namespace game {

std::vector<int> keepaway_tiles(const TaskSpec& task) {
  const auto config = keepaway::parse_keepaway_name(task.name);
  const auto widths = keepaway::framework_tile_widths({config.keepers, config.takers});
  if (widths.size() != task.state_variables.size())
    throw InputError(fmt::format("{}: {} state variables, but {} tile widths", task.name, task.state_variables.size(), widths.size()));
  std::vector<int> tiles;
  for (std::size_t i = 0; i < widths.size(); ++i) {
    const auto& v = task.state_variables[i];
    tiles.push_back(std::max(1, static_cast<int>(std::lround((v.high - v.low) / widths[i]))));
  }
  return tiles;
}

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
  if (keepaway::is_keepaway_name(task.name)) {
    d.tile_coding = {TileCodingSpec::Layout::PerVariable, 32, keepaway_tiles(task), 0};
    d.sarsa = {0.1, 0.0, 1.0, 0.01, 0.01};
    d.threshold_steps = 0;  // Keepaway's threshold is in episode seconds, set by the experiment
    return d;
  }
  throw InputError(fmt::format("no learning defaults for environment '{}'", task.name));
}

}  // namespace game
