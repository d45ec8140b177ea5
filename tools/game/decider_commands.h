#pragma once
// The command line's tasks of one or many deciders in simulated time (every SMDP task family:
// Keepaway, a plug-in's), through their decision process and the generic learner
// (rl/sarsa_deciders.h, transfer/decider_learning.h): `game agent train`, `game agent eval`,
// `game env rollout`, and the deciders `data collect` replays or trains.

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "game/cli.h"
#include "game/train_options.h"
#include "rl/agent_file.h"

namespace game {
class DecisionProcess;
class SarsaDeciders;
}  // namespace game

namespace game::cli {

// Deciders from a loaded agent file (`path`, for messages) trained on (or transferred to)
// `process`'s task, learning on; throws InputError naming the file when its task differs.
std::unique_ptr<SarsaDeciders> deciders_from(LoadedAgent&& loaded, const std::string& path, const DecisionProcess& process, std::uint64_t seed);
// The same deciders acting only: learning off, exploring at `epsilon` (eval, rollout, replay).
std::unique_ptr<SarsaDeciders> acting_deciders_from(LoadedAgent&& loaded, const std::string& path, const DecisionProcess& process,
                                                    std::uint64_t seed, double epsilon);

// {"episodes", "mean_seconds", "median_seconds", "stderr_seconds"} of episode lengths.
nlohmann::json seconds_summary(const std::vector<double>& seconds);

// `game agent train --env TASK --hours H`: prints a JSON summary; --curve writes
// episode,sim_hours,seconds.
void run_decider_train(const TrainOptions& o, const GlobalOptions& global);

// `game agent eval` of an agent file of such a task: `episodes` episodes, learning off, at
// `epsilon`; prints the episode lengths' summary, decisions and each episode's base steps.
void run_decider_eval(const std::string& path, LoadedAgent&& loaded, int episodes, double epsilon, const GlobalOptions& global);

struct DeciderRolloutOptions {
  std::string env;
  std::string policy;  // one of the family's fixed policies; empty: its default, or the agent's with --agent
  std::string agent;
  int episodes = 100;
  double epsilon = 0.0;
  std::string trace;
};

// `game env rollout` of such a task: `episodes` episodes of a fixed policy of its family
// (TaskFamily::fixed_policies) or of an agent file's deciders, learning off; prints
// {"env", "policy", "seed", "episodes", "mean_seconds", "median_seconds", "stderr_seconds",
// "mean_decisions", "wall_seconds", "sim_seconds_per_wall_second", ...} and what the family's
// recorder adds (TaskFamily::rollout_recorder); --trace writes the family's trace.
void run_decider_rollout(const DeciderRolloutOptions& o, const GlobalOptions& global);

}  // namespace game::cli
