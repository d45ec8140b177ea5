#pragma once
// What a task family adds to `game env rollout` of a decision process, beyond the episodes'
// lengths that every rollout prints: a family may record its decisions and base steps (a
// trace) and add its own fields to the rollout's JSON (Keepaway: how each episode ended).
// TaskFamily::rollout_recorder makes one for a process of the family.

#include <nlohmann/json.hpp>

#include "envs/decision_process.h"
#include "util/random.h"

namespace game {

class RolloutRecorder {
 public:
  virtual ~RolloutRecorder() = default;
  // The policy the episodes run with: `inner`, or one that records its decisions and then asks
  // `inner` (the recorder keeps it; `inner` outlives the recorder).
  virtual DecisionPolicy& policy(DecisionPolicy& inner) { return inner; }
  virtual void begin_episode(int /*episode*/) {}
  // After the episode's last base step, the process not yet reset.
  virtual void end_episode() {}
  // Its fields of the rollout's JSON.
  virtual void add_summary(nlohmann::json& /*summary*/) const {}
};

// Uniform over the actions at every decision, from one stream: the "random" fixed policy of
// every family.
class UniformRandomPolicy final : public DecisionPolicy {
 public:
  UniformRandomPolicy(int num_actions, std::uint64_t seed) : num_actions_(num_actions), rng_(seed) {}
  int choose(int, const std::vector<double>&, long) override { return static_cast<int>(rng_.below(static_cast<std::uint64_t>(num_actions_))); }

 private:
  int num_actions_;
  Rng rng_;
};

}  // namespace game
