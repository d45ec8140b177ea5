#pragma once
// `game agent transfer`: an agent file of one task started from another task's agent file by a
// registered transfer method (transfer/transfer_method.h; the target's family's default unless
// --method), through an intertask mapping; writes the target's agent file, to train on with
// `agent train --init`. Methods whose start is a prior (Q-value reuse) are refused: an agent
// file holds weights only.

#include <optional>
#include <string>

#include "game/cli.h"

namespace game::cli {

struct AgentTransferOptions {
  std::string source;  // agent file of the source task
  std::string target_env;
  std::string mapping;  // "handcoded" or "state genes|action genes", by index or source name
  std::string out;
  std::string method;                  // empty: the target family's default
  std::string settings;                // the method's settings as a JSON object
  std::optional<double> weight_scale;  // the CMAC methods' settings, over `settings`
  std::optional<std::string> rule;
};

void run_agent_transfer(const AgentTransferOptions& o, const GlobalOptions& global);

}  // namespace game::cli
