#include "game/train_options.h"

#include <fmt/format.h>

#include "game/cli.h"
#include "rl/tile_coder.h"
#include "util/errors.h"
#include "util/memory_budget.h"

namespace game::cli {

LearningDefaults learning_settings(const TrainOptions& o, const TaskSpec& task) {
  LearningDefaults d = learning_defaults(task);
  if (o.alpha) d.sarsa.alpha = *o.alpha;
  if (o.lambda) d.sarsa.lambda = *o.lambda;
  if (o.gamma) d.sarsa.gamma = *o.gamma;
  if (o.epsilon) d.sarsa.epsilon = *o.epsilon;
  if (o.trace_cutoff) d.sarsa.trace_cutoff = *o.trace_cutoff;
  if (o.threshold) d.threshold_steps = *o.threshold;
  if (o.tilings) d.tile_coding.tilings = *o.tilings;
  if (!o.tiles.empty()) {
    auto tiles = parse_int_list(o.tiles, "--tiles");
    if (tiles.size() == 1) tiles.assign(static_cast<std::size_t>(task.num_state_variables()), tiles[0]);
    if (tiles.size() != static_cast<std::size_t>(task.num_state_variables()))
      throw InputError(fmt::format("--tiles: give 1 or {} values for {}, got {}", task.num_state_variables(), task.name, tiles.size()));
    d.tile_coding.tiles = tiles;
  }
  d.sarsa.validate();
  d.tile_coding.validate();
  // The weights and traces a learner holds, and the file's copy when it is saved: a tiling typed
  // too fine is refused now, not with bad_alloc after the training.
  const long double features = static_cast<long double>(make_tile_coder(d.tile_coding)->num_features());
  refuse_beyond_memory(3.0L * features * task.num_actions() * sizeof(double), "agent train",
                       fmt::format("{:.3g} features x {} actions of weights, traces and the saved copy", static_cast<double>(features), task.num_actions()),
                       "lower --tiles or --tilings");
  return d;
}

nlohmann::json settings_json(const SarsaSettings& s, const TileCodingSpec& c) {
  return {{"sarsa", {{"alpha", s.alpha}, {"lambda", s.lambda}, {"gamma", s.gamma}, {"epsilon", s.epsilon}, {"trace_cutoff", s.trace_cutoff}}},
          {"tile_coding", {{"layout", layout_name(c.layout)}, {"tilings", c.tilings}, {"tiles", c.tiles}, {"table_size", c.table_size}}}};
}

}  // namespace game::cli
