#pragma once
// `game experiment mountain-car`: the paper's whole chain on Mountain Car, as one resumable run.
//   1. the MC2D source agent, trained for `source_episodes` while recorded (D_source);
//   2. D_target: `target_exploration_episodes` random MC3D episodes;
//   3. the MC3D transition networks (grid search, k-fold CV);
//   4. GAME, GAME-RMHC (search_trials x search_fes) and MASTER;
//   5. the target agents: no transfer; Q-value reuse through the hand-coded mapping and through
//      GAME's and GAME-RMHC's best mappings (one agent where they found the same mapping); and
//      MASTER's blended agent (blended_q_value_reuse.h: its best state mapping, every source
//      action weighted by 1/MSE of its single action mapping);
//   6. with `tuning`, each agent's Sarsa settings from the grid on tuning seeds (not trial
//      seeds; mountain_car_config.h), written to tuning/AGENT.json;
//   7. every agent trained to the threshold (moving average of steps over threshold_window
//      episodes <= threshold_steps), `transfer_trials` trials each; trial k of every agent uses
//      seed + k (common random numbers across agents);
//   8. summary.json (Table I with MASTER's score as the paper reports it, the chosen settings
//      and tuning grids, time to threshold, curve shapes, rank-sum tests, hypotheses) and,
//      through experiments/mountain_car_report.py, report.md with Figure 1 and Figure 3.
//
// Files go to the output folder as each step finishes (written atomically); a killed run goes
// on with resume and ends with the same results as an uninterrupted one.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "experiments/runner/mountain_car_config.h"
#include "experiments/runner/run_folder.h"

namespace game {

// Returns the summary (also written to OUT/summary.json).
nlohmann::json run_mountain_car_experiment(const MountainCarExperimentConfig& config, const ExperimentOptions& options,
                                           const ExperimentProgress& progress = {});

}  // namespace game
