#pragma once
// Keepaway's own commands: `game env rollout` of Keepaway (its fixed policies, the ends of its
// episodes, traces) and `game agent transfer` (CMAC weight transfer between Keepaway tasks).
// Training and evaluating keepers is generic (decider_commands.h).

#include <memory>
#include <optional>
#include <string>

#include "game/cli.h"
#include "game/train_options.h"
#include "rl/agent_file.h"

namespace game::cli {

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
