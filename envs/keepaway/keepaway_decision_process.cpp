#include "envs/keepaway/keepaway_decision_process.h"

namespace game::keepaway {

KeepawayDecisionProcess::KeepawayDecisionProcess(const KeepawayConfig& config) : task_(config) {
  task_.set_cycle_observer([this](const KeepawaySmdp&) { after_cycle(); });
}

void KeepawayDecisionProcess::after_cycle() {
  if (cycle_observer_) cycle_observer_(task_);
  const int keeper = task_.cycle_keeper();
  if (!observer_ || keeper < 0) return;
  // A decision starts from the decision's state; a repeated pass from where the same keeper's
  // previous cycle ended (the repeat comes the very next cycle). Both ends are the keeper's own
  // view, as the decision's state is (its world model; the true state with "full" perception).
  if (task_.cycle_decided()) before_ = task_.state();
  compute_state(task_.view_of(keeper), keeper, after_);
  const bool terminal = task_.done() && task_.end() != EpisodeEnd::TimeLimit;
  observer_({keeper, &before_, task_.cycle_action(), &after_, terminal});
  before_.swap(after_);
}

}  // namespace game::keepaway
