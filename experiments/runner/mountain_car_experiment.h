#pragma once
// `game experiment mountain-car`: the paper's whole chain on Mountain Car, as one resumable run.
//   1. the MC2D source agent, trained for `source_episodes` while recorded (D_source);
//   2. D_target: `target_exploration_episodes` random MC3D episodes;
//   3. the MC3D transition networks (grid search, k-fold CV);
//   4. GAME, GAME-RMHC (search_trials x search_fes) and MASTER;
//   5. MC3D agents trained to the threshold (moving average of steps over threshold_window
//      episodes <= threshold_steps) with no transfer, the hand-coded mapping and the best mapping
//      of each searcher (Q-value reuse), `transfer_trials` trials each; trial k of every agent
//      uses seed + k (common random numbers across agents);
//   6. summary.json (Table I, time to threshold, rank-sum tests, hypotheses) and, through
//      experiments/mountain_car_report.py, report.md with Figure 1 and Figure 3.
// Every target agent uses the paper's MC3D settings (alpha 0.75, lambda 0.99, gamma 1, epsilon
// 0.01, 8 tilings of 8 tiles per variable), unchanged by transfer: no re-tuning.
//
// Files go to the output folder as each step finishes (written atomically); a killed run goes
// on with resume and ends with the same results as an uninterrupted one.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "models/grid.h"
#include "search/game_search.h"

namespace game {

struct MountainCarExperimentConfig {
  std::uint64_t seed = 1;
  int source_episodes = 100;
  int target_exploration_episodes = 50;
  int folds = 5;
  double test_fraction = 0.2;
  GridSpec grid;
  nlohmann::json grid_json = nlohmann::json::object();
  int search_trials = 10;
  long search_fes = 240;
  GameSettings game;
  int transfer_trials = 30;
  double threshold_steps = 1000;
  int threshold_window = 10;
  int curve_episodes = 100;
  int max_episodes = 1000;

  // Defaults overridden by the keys present; an unknown key or a wrong type is refused with
  // `origin` and the key named.
  static MountainCarExperimentConfig from_json(const nlohmann::json& j, const std::string& origin);
  nlohmann::json to_json() const;
};

struct ExperimentOptions {
  std::string out = "results/mc";
  bool resume = false;
  bool force = false;
  int threads = 1;
  std::string report_script;  // experiments/mountain_car_report.py
};

// stage, done, total, seconds elapsed
using ExperimentProgress = std::function<void(const std::string& stage, long done, long total)>;

// Returns the summary (also written to OUT/summary.json).
nlohmann::json run_mountain_car_experiment(const MountainCarExperimentConfig& config, const ExperimentOptions& options,
                                           const ExperimentProgress& progress = {});

}  // namespace game
