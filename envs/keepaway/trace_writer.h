#pragma once
// Writing Keepaway episodes as JSON lines, for the viewer (tools/keepaway_viewer.py) and for
// anyone's own analysis. The first line describes the task:
//   {"format": "game-keepaway-trace", "version": 1, "env", "field_size", "keepers", "takers",
//    "player_radius", "ball_radius", "kickable_distance", "cycle_seconds", "actions": [...]}
// then, per cycle of every episode (positions in metres):
//   {"episode": e, "cycle": c, "ball": [x, y], "keepers": [[x, y], ...], "takers": [...],
//    "facing": [radians, keepers then takers], "taker_cycles": n}
// a line per decision, written before the action is carried out:
//   {"episode": e, "cycle": c, "decision": {"keeper": k, "action": "Pass2", "to": k2 or null}}
// and one per episode end: {"episode": e, "end": "taken", "cycles": c, "seconds": s}.

#include <ostream>
#include <string>

#include "envs/keepaway/keeper_policy.h"

namespace game::keepaway {

class TraceWriter {
 public:
  // Writes the header line.
  TraceWriter(std::ostream& out, const KeepawaySmdp& task);
  void begin_episode(int episode) { episode_ = episode; }
  void cycle(const KeepawaySmdp& task);
  void decision(const KeepawaySmdp& task, int action);
  void end_episode(const KeepawaySmdp& task);

 private:
  std::ostream& out_;
  int episode_ = 0;
};

// A policy that records every decision of `inner` into `trace`.
class TracedPolicy final : public KeeperPolicy {
 public:
  TracedPolicy(KeeperPolicy& inner, TraceWriter& trace, const KeepawaySmdp& task) : inner_(inner), trace_(trace), task_(task) {}
  void begin_episode() override { inner_.begin_episode(); }
  int choose(int keeper, const std::vector<double>& state, long cycle) override;
  void end_episode(long cycle, bool truncated) override { inner_.end_episode(cycle, truncated); }

 private:
  KeeperPolicy& inner_;
  TraceWriter& trace_;
  const KeepawaySmdp& task_;
};

}  // namespace game::keepaway
