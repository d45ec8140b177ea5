#pragma once
// What Keepaway adds to `game env rollout` (envs/rollout_recorder.h): how each episode ended
// ("ends": ball out of the field, taken, time limit) and, with a trace, every cycle and decision
// as JSON lines (trace_writer.h, for tools/keepaway_viewer.py).

#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <string>

#include "envs/keepaway/keepaway_decision_process.h"
#include "envs/keepaway/trace_writer.h"
#include "envs/rollout_recorder.h"

namespace game::keepaway {

class KeepawayRolloutRecorder final : public RolloutRecorder {
 public:
  // `trace`: where the trace goes (nullptr: none); the recorder watches the process's cycles
  // while it lives (KeepawayDecisionProcess::set_cycle_observer).
  KeepawayRolloutRecorder(KeepawayDecisionProcess& process, std::ostream* trace);
  ~KeepawayRolloutRecorder() override;
  KeepawayRolloutRecorder(const KeepawayRolloutRecorder&) = delete;
  KeepawayRolloutRecorder& operator=(const KeepawayRolloutRecorder&) = delete;

  DecisionPolicy& policy(DecisionPolicy& inner) override;
  void begin_episode(int episode) override;
  void end_episode() override;
  void add_summary(nlohmann::json& summary) const override;

 private:
  KeepawayDecisionProcess& process_;
  KeepawaySmdp& task_;
  std::optional<TraceWriter> trace_;
  std::unique_ptr<TracedPolicy> traced_;
  std::map<std::string, int> ends_;
};

}  // namespace game::keepaway
