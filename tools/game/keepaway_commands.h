#pragma once
// The Keepaway side of `game agent train`, `game agent eval` and `game env rollout`: Keepaway
// runs as a multi-keeper SMDP (envs/keepaway/keepaway_smdp.h), counted in simulated time.

#include <memory>
#include <optional>
#include <string>

#include "game/cli.h"
#include "game/train_options.h"
#include "rl/agent_file.h"

namespace game {
class DecisionProcess;
class SarsaDeciders;
}

namespace game::cli {

// Deciders from a loaded agent file (`path`, for messages) trained on (or transferred to)
// `process`'s task, learning on; throws InputError naming the file when its task differs.
std::unique_ptr<SarsaDeciders> keepers_from(LoadedAgent&& loaded, const std::string& path, const DecisionProcess& process, std::uint64_t seed);

// `game agent train --env keepaway-NvM --hours H`: prints a JSON summary; --curve writes
// episode,sim_hours,seconds.
void run_keepaway_train(const TrainOptions& o, const GlobalOptions& global);

struct KeepawayTransferOptions {
  std::string source;  // agent file of the source keepers
  std::string target_env;
  std::string mapping;  // "state genes|action genes", by index or source name
  std::string out;
  double weight_scale = 1.0;
  std::string rule = "jmlr2007";  // cmac_weight_transfer.h's rules: jmlr2007, copy
};

// `game agent transfer`: CMAC weight transfer of a Keepaway agent file through a mapping;
// writes an agent file for the target task (train on with `agent train --init`).
void run_keepaway_transfer(const KeepawayTransferOptions& o, const GlobalOptions& global);

struct KeepawayRolloutOptions {
  std::string env;
  std::string policy;  // random, hold, handcoded; empty: handcoded, or the agent's when --agent
  std::string agent;
  int episodes = 100;
  double epsilon = 0.0;
  std::string trace;
};

// Prints {"episodes", "mean_seconds", "median_seconds", "stderr_seconds", ...} as JSON;
// --trace writes every cycle as JSON lines (envs/keepaway/trace_writer.h). `loaded`: the
// agent file o.agent, already loaded by the caller (it is moved from).
void run_keepaway_rollout(const KeepawayRolloutOptions& o, const GlobalOptions& global, LoadedAgent* loaded = nullptr);

}  // namespace game::cli
