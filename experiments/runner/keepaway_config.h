#pragma once
// The Keepaway experiment's settings: experiments/keepaway.json's keys, each with the default
// it takes when the key is absent (the paper's sizes, from Section V and the authors' scripts):
//   seed 1; source_env "keepaway-3v2-full", target_env "keepaway-4v3-full" (players on the
//              exact state until the server's perception, the envs' default, matches the
//              published lengths: docs/results.md; the report names it as a departure);
//   source_hours 4       the source keepers learn this long while recorded (D_source);
//   transition "cycle"   the authors' miner (one tuple per cycle with the ball), or "decision";
//   shared_weights false each keeper its own weights, as the paper ("Each keeper is controlled
//              by a separate agent"); true shares one set (a departure the report names);
//   target_episodes 1000 random 4v3 episodes (D_target);
//   folds 5, test_fraction 0.2, grid: the authors' 4v3 grid, hidden (20), (40), (60), (20,20),
//              (40,40), (60,60) x logistic, tanh, relu x learning rates 0.001, 0.01, 0.1, 0.2 x
//              epochs 10, 30, 60 (models/grid.h keys; 216 settings);
//   search_trials 10, search_fes 2000;
//   searchers {"game": {population 100, crossover_rate 0.8, fusion, mutation_rate 0.04,
//              tournament 10, elite 5}, "rmhc": {}, "exact-actions": {"search": "rmhc",
//              "fes": 667}, "map-elites": {}} (registered names, search/searcher_factory.h, and
//              a searcher's own "fes"/"trials", searcher_config.h; MASTER is refused: 4 x 3 x
//              13^19 single action evaluations);
//   trial_agents true   beside each searcher's agent on its best mapping (the paper's), one over
//              its trials' mappings ("NAME-trials": transfer trial k uses search trial k's);
//   transfer_trials 30, threshold_seconds 9, threshold_window 1000 (episodes), max_hours 40
//              (a trial that has not reached the threshold by then is "never reached"; 9 s and
//              40 h by the paper's rule on 4v3-full per-keeper learners, docs/results.md);
//   weight_scale 1 (the transferred weights' factor; 1 = the paper's copy);
//   cmac_transfer "jmlr2007" (Taylor, Stone & Liu's rho_CMAC, transfer/cmac_weight_transfer.h)
//              or "copy" (the tile-by-tile copy this project ran before);
//   curve_step_hours 0.25 (Figure 4's sampling of each trial's windowed mean).

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/runner/searcher_config.h"
#include "models/grid.h"

namespace game {

struct KeepawayExperimentConfig {
  std::uint64_t seed = 1;
  std::string source_env = "keepaway-3v2-full";
  std::string target_env = "keepaway-4v3-full";
  double source_hours = 4.0;
  std::string transition = "cycle";
  bool shared_weights = false;
  int target_episodes = 1000;
  int folds = 5;
  double test_fraction = 0.2;
  GridSpec grid;
  nlohmann::json grid_json;
  int search_trials = 10;
  long search_fes = 2000;
  SearcherSettings searchers;  // in the registry's order (searcher_config.h)
  bool trial_agents = true;
  int transfer_trials = 30;
  double threshold_seconds = 9.0;
  int threshold_window = 1000;
  double max_hours = 40.0;
  double weight_scale = 1.0;
  std::string cmac_transfer = "jmlr2007";
  double curve_step_hours = 0.25;

  KeepawayExperimentConfig();
  // Defaults overridden by the keys present; refuses unknown keys and values out of range,
  // naming `origin` and the key.
  static KeepawayExperimentConfig from_json(const nlohmann::json& j, const std::string& origin);
  nlohmann::json to_json() const;
};

}  // namespace game
