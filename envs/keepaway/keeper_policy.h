#pragma once
// What decides for the keeper with the ball, and running one episode with it. A policy sees
// the decider's world id, its state vector (state_features.h) and the cycle; one policy
// object decides for every keeper (a learning policy keeps per-keeper bookkeeping).
// The fixed policies of the literature are here: random, always hold, and the hand-coded
// keeper of the keepaway framework.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "envs/decision_process.h"
#include "envs/keepaway/keepaway_decision_process.h"
#include "envs/keepaway/keepaway_smdp.h"
#include "envs/rollout_recorder.h"
#include "util/random.h"

namespace game::keepaway {

// A keeper policy is a decision process's policy: choose(keeper, state, cycle) when keeper
// `keeper` can kick at `cycle` returns an action index (0 = Hold, i - 1 = Pass i), and
// end_episode(cycle, truncated) is told whether the time limit cut the episode off.
using KeeperPolicy = DecisionPolicy;

class AlwaysHoldKeeper final : public KeeperPolicy {
 public:
  int choose(int, const std::vector<double>&, long) override { return 0; }
};

// Hold while the nearest taker is more than kSafeDistance away; otherwise the best of
// holding (score kHoldScore) and passing to Ki (score 4 min_dist(Ki,T) + min_ang(Ki,K1,T),
// metres and degrees).
class HandCodedKeeper final : public KeeperPolicy {
 public:
  static constexpr double kSafeDistance = 5.0;  // m
  static constexpr double kHoldScore = 90.0;
  explicit HandCodedKeeper(const StateLayout& layout) : layout_(layout) {}
  int choose(int, const std::vector<double>& state, long) override;

 private:
  StateLayout layout_;
};

// "random" (UniformRandomPolicy), "hold" or "handcoded"; throws InputError for any other name.
std::unique_ptr<KeeperPolicy> make_fixed_policy(const std::string& name, const KeepawaySmdp& task, std::uint64_t seed);
// The names, the framework's hand-coded keeper (the default) first.
std::vector<std::string> fixed_policy_names();

struct KeepawayEpisode {
  long cycles = 0;
  double seconds = 0.0;
  long decisions = 0;
  EpisodeEnd end = EpisodeEnd::None;
};

// One episode of the process (run_decision_episode), every decision by `policy`, with how it
// ended.
KeepawayEpisode run_keepaway_episode(KeepawayDecisionProcess& process, KeeperPolicy& policy, std::uint64_t seed);

}  // namespace game::keepaway
