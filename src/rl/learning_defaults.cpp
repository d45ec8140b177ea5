#include "rl/learning_defaults.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "envs/keepaway/keepaway_config.h"
#include "util/errors.h"

namespace game {

std::vector<int> keepaway_tiles(const TaskSpec& task) {
  std::vector<int> tiles;
  for (const auto& v : task.state_variables) {
    const bool angle = v.name.rfind("min_ang", 0) == 0;
    const double width = angle ? kKeepawayAngleTileWidth : kKeepawayDistanceTileWidth;
    tiles.push_back(std::max(1, static_cast<int>(std::lround((v.high - v.low) / width))));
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
