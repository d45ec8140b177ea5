#pragma once
// The Mountain Car experiment's settings: experiments/mountain_car.json's keys, each with the
// default it takes when the key is absent (a config without a key runs as this struct says).
//
// The target agents' Sarsa(lambda) settings:
//   - no transfer: the paper's tuned MC3D settings (alpha 0.75, lambda 0.99, gamma 1, epsilon
//     0.01, 8 tilings of 8 tiles per variable), always;
//   - transfer agents: `transfer_sarsa` (keys alpha, lambda, epsilon over those same defaults),
//     unless `tuning` is given: then each transfer agent gets the best setting of the tuning
//     grid (sarsa_tuning.h), scored on tuning seeds that are not trial seeds, and no transfer
//     runs the same grid once to show whether the paper's settings still win here (it keeps
//     them either way). Without both keys every agent uses the paper's settings, as before.
//   "tuning": {"alpha": [0.1, 0.2, 0.5, 0.75], "lambda": [0.5, 0.9, 0.99], "epsilon": [],
//              "seeds": 3, "episodes": 250}   (absent keys take these values; an empty epsilon
//              list keeps each agent's own, transfer_sarsa's for transfer agents; null: no tuning)

#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "experiments/runner/searcher_config.h"
#include "models/grid.h"
#include "rl/sarsa_lambda.h"
#include "transfer/sarsa_tuning.h"

namespace game {

// The MC3D learner's defaults (rl/learning_defaults.h): alpha 0.75, lambda 0.99, epsilon 0.01.
SarsaSettings mc3d_sarsa_defaults();

struct MountainCarExperimentConfig {
  MountainCarExperimentConfig();

  std::uint64_t seed = 1;
  int source_episodes = 100;
  int target_exploration_episodes = 50;
  int folds = 5;
  double test_fraction = 0.2;
  GridSpec grid;
  nlohmann::json grid_json = nlohmann::json::object();
  int search_trials = 10;
  long search_fes = 240;
  SearcherSettings searchers;  // game, rmhc, master, exact-actions, map-elites (searcher_config.h)
  int transfer_trials = 30;
  double threshold_steps = 1000;
  int threshold_window = 10;
  int curve_episodes = 100;
  int max_episodes = 1000;
  SarsaSettings transfer_sarsa = mc3d_sarsa_defaults();
  std::optional<SarsaGrid> tuning;

  // Defaults overridden by the keys present; an unknown key, a wrong type or a value out of
  // range is refused with `origin` and the key named.
  static MountainCarExperimentConfig from_json(const nlohmann::json& j, const std::string& origin);
  nlohmann::json to_json() const;
};

}  // namespace game
