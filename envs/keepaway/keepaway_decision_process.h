#pragma once
// Keepaway as a decision process: the deciders are the keepers (world ids 0..N-1), a decision
// comes only with the ball kickable, a base step is a 100 ms cycle and each one in possession
// is worth +1. Its base-step transitions are the keepaway data miner's (the authors' GAME/utils/
// data_miners.py parse_rcg_and_fill_trans_df): one per cycle in which a keeper acts on the
// ball (a decision, or a pass it repeats), from that keeper's view at the cycle's start and end.
// The view is the keeper's world model with the default perception (the state its decisions
// read); the authors' miner reads the game log's true positions, which "full" perception gives.

#include <functional>

#include "envs/decision_process.h"
#include "envs/keepaway/keepaway_smdp.h"

namespace game::keepaway {

class KeepawayDecisionProcess final : public DecisionProcess {
 public:
  explicit KeepawayDecisionProcess(const KeepawayConfig& config);

  const TaskSpec& spec() const override { return task_.spec(); }
  const char* kind() const override { return "smdp"; }
  const char* time_unit() const override { return "cycle"; }
  double seconds_per_step() const override { return kCycleSeconds; }
  double reward_per_step() const override { return 1.0; }
  int num_deciders() const override { return task_.config().keepers; }

  void reset(std::uint64_t seed) override { task_.reset(seed); }
  bool done() const override { return task_.done(); }
  bool truncated() const override { return task_.end() == EpisodeEnd::TimeLimit; }
  int decider() const override { return task_.decider(); }
  const std::vector<double>& state() const override { return task_.state(); }
  void observe(int decider, std::vector<double>& out) const override { compute_state(task_.view_of(decider), decider, out); }
  void act(int action) override { task_.act(action); }
  long time() const override { return task_.cycle(); }
  void set_base_step_observer(BaseStepObserver observer) override { observer_ = std::move(observer); }
  // Called after every cycle with the simulation, before the base-step observer (a rollout's
  // trace). The process keeps the simulation's own cycle observer for itself.
  void set_cycle_observer(std::function<void(const KeepawaySmdp&)> observer) { cycle_observer_ = std::move(observer); }

  KeepawaySmdp& smdp() { return task_; }

 private:
  void after_cycle();

  KeepawaySmdp task_;
  BaseStepObserver observer_;
  std::function<void(const KeepawaySmdp&)> cycle_observer_;
  std::vector<double> before_, after_;  // the acting keeper's view at the start and end of the cycle
};

}  // namespace game::keepaway
