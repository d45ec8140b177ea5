#include "envs/keepaway/keepaway_decision_process.h"

namespace game::keepaway {

KeepawayDecisionProcess::KeepawayDecisionProcess(const KeepawayConfig& config) : task_(config) {
  task_.set_cycle_observer([this](const KeepawaySmdp&) { after_cycle(); });
}

void KeepawayDecisionProcess::after_cycle() {
  const int keeper = task_.cycle_keeper();
  if (!observer_ || keeper < 0) return;
  // A decision starts from the decision's state; a repeated pass from where the same keeper's
  // previous cycle ended (the repeat comes the very next cycle).
  if (task_.cycle_decided()) before_ = task_.state();
  compute_state(task_.world(), keeper, after_);
  const bool terminal = task_.done() && task_.end() != EpisodeEnd::TimeLimit;
  observer_({keeper, &before_, task_.cycle_action(), &after_, terminal});
  before_.swap(after_);
}

}  // namespace game::keepaway
