#include "envs/keepaway/keepaway_rollout.h"

#include <nlohmann/json.hpp>

namespace game::keepaway {

KeepawayRolloutRecorder::KeepawayRolloutRecorder(KeepawayDecisionProcess& process, std::ostream* trace)
    : process_(process), task_(process.smdp()) {
  if (!trace) return;
  trace_.emplace(*trace, task_);
  process_.set_cycle_observer([this](const KeepawaySmdp& t) { trace_->cycle(t); });
}

KeepawayRolloutRecorder::~KeepawayRolloutRecorder() {
  if (trace_) process_.set_cycle_observer({});
}

DecisionPolicy& KeepawayRolloutRecorder::policy(DecisionPolicy& inner) {
  if (!trace_) return inner;
  traced_ = std::make_unique<TracedPolicy>(inner, *trace_, task_);
  return *traced_;
}

void KeepawayRolloutRecorder::begin_episode(int episode) {
  if (trace_) trace_->begin_episode(episode);
}

void KeepawayRolloutRecorder::end_episode() {
  if (trace_) trace_->end_episode(task_);
  ++ends_[episode_end_name(task_.end())];
}

void KeepawayRolloutRecorder::add_summary(nlohmann::json& summary) const { summary["ends"] = ends_; }

}  // namespace game::keepaway
