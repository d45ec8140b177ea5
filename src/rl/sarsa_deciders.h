#pragma once
// SMDP Sarsa(lambda) for a decision process of one or many deciders (envs/decision_process.h):
// each decider has its own learner (its own current state, action and traces) and, by default,
// its own weights; with `shared` all of them read and update one set. A decider's reward for a
// decision is the process's reward per base step times the base steps until its own next
// decision (or the end of the episode), which is also the duration of that SMDP step. The agent
// file holds one weight set per decider, or the shared one.
//
// Keepaway's deciders are the keepers with the ball: per-keeper weights are the paper's ("Each
// keeper is controlled by a separate agent") and Stone, Sutton & Kuhlmann's (2005); shared
// weights (`game agent train --shared-weights`, the experiment's "shared_weights": true) are a
// departure that the Keepaway report names. What sharing changes there: the state is
// egocentric (K1 is whoever has the ball, the others sorted by distance), so every keeper
// faces the same decision problem, and one set of weights gets N keepers' experience. Measured
// (experiments/keepaway_figures.sh, 3v2 on 20 x 20 m, 30 simulated hours, seeds 1-3, greedy
// mean episode over 1000 episodes): shared 14.7, 18.2, 14.9 s; per-keeper 11.0, 12.0, 13.4 s;
// hand-coded keepers 10.7 s. Shared keepers pass the hand-coded ones after 3-5 simulated
// hours; per-keeper ones after 15-20.

#include <cstdint>
#include <memory>
#include <vector>

#include "envs/environment.h"
#include "envs/decision_process.h"
#include "rl/sarsa_lambda.h"

namespace game {

class SarsaDeciders final : public DecisionPolicy {
 public:
  // Fresh learners (weights zero) for `process`'s task, deciders and reward.
  SarsaDeciders(const DecisionProcess& process, const TileCodingSpec& tiles, const SarsaSettings& settings, bool shared, std::uint64_t seed);
  // Learners from given agents (loaded or transferred): one agent whose weights all deciders
  // share, or one per decider. Throws InputError for another count or a mismatched task.
  SarsaDeciders(const DecisionProcess& process, std::vector<std::unique_ptr<SarsaLambda>> agents, std::uint64_t seed);

  void begin_episode() override;
  int choose(int decider, const std::vector<double>& state, long time) override;
  void end_episode(long time, bool truncated) override;

  bool shared() const { return shared_; }
  const SarsaLambda& agent(int decider) const { return *agents_[static_cast<std::size_t>(decider)]; }
  // What an agent file stores: the shared agent, or every keeper's.
  std::vector<const SarsaLambda*> weight_sets() const;
  std::vector<SarsaLambda*> mutable_weight_sets();  // for transfer that initialises them
  void set_learning(bool on);
  void set_epsilon(double epsilon);
  long decisions() const { return decisions_; }

 private:
  void add_sharing_deciders(int deciders, std::uint64_t seed);
  // Shared deciders all use the first learner's weights, so it alone stands for the set.
  std::size_t weight_set_count() const { return shared_ ? 1 : agents_.size(); }

  TaskSpec task_;
  double reward_per_step_ = 1.0;
  bool shared_ = false;
  std::vector<std::unique_ptr<SarsaLambda>> agents_;
  std::vector<long> last_decision_;  // base step of each decider's last decision, -1 before its first
  std::vector<double> scaled_;
  long decisions_ = 0;
};

}  // namespace game
