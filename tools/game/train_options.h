#pragma once
// `game agent train`'s options, shared by the MDP and the SMDP trainers: options
// left unset take the task's learning defaults (rl/learning_defaults.h).

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "envs/environment.h"
#include "rl/learning_defaults.h"

namespace game::cli {

struct TrainOptions {
  std::string env;
  std::optional<int> episodes;  // MDP tasks: default 100; SMDP tasks: an optional cap
  std::optional<double> hours;  // SMDP tasks: simulated hours to train (default 4)
  bool shared_weights = false;  // SMDP tasks: one set of weights for all deciders (default: one per decider, as the paper)
  std::string init;             // SMDP tasks: start from this agent file (e.g. from `agent transfer`)
  std::optional<double> alpha, lambda, gamma, epsilon, trace_cutoff, threshold;
  std::optional<int> tilings;
  std::string tiles;
  std::optional<int> max_steps;
  std::string out;
  std::string curve;
};

// The task's defaults with the options' overrides applied; throws InputError for bad values.
LearningDefaults learning_settings(const TrainOptions& o, const TaskSpec& task);

// {"sarsa": {...}, "tile_coding": {...}} for training summaries.
nlohmann::json settings_json(const SarsaSettings& sarsa, const TileCodingSpec& tiles);

}  // namespace game::cli
