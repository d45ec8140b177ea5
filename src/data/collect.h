#pragma once
// Recording datasets by running a task: with uniformly random actions (the paper's target
// exploration: 50 MC3D episodes, 1000 random 4v3 Keepaway episodes), with a learner that learns
// while it is recorded (the paper's source data: "trained the source agent and collected
// transitions for 100 episodes"; 3v2 keepers for 4 simulated hours), or with a saved agent
// replayed as it is (learning off). Any registered task runs through its decision process.

#include <cstdint>
#include <functional>
#include <string>

#include "data/transition_dataset.h"
#include "envs/decision_process.h"
#include "envs/environment.h"
#include "rl/sarsa_lambda.h"
#include "util/random.h"
#include "util/seed_streams.h"

namespace game {

using EpisodeProgress = std::function<void(int episode, long tuples)>;

// How rows are cut from a run: "decision", from a decision to the same decider's next (an SMDP
// transition, duration = the base steps between), or "cycle", one row per base step in which a
// decider is in control (the keepaway data miner's; for an MDP the two are the same).
enum class TransitionKind { Decision, Cycle };
TransitionKind parse_transition_kind(const std::string& name);
const char* transition_kind_name(TransitionKind kind);

struct CollectionPlan {
  long episodes = 0;           // stop after this many episodes (0: no limit)
  double simulated_hours = 0;  // or once this much simulated time has run (0: no limit)
  std::uint64_t seed = 0;      // episode i starts from derive_seed(seed, kEpisodeStream, i)
  TransitionKind transition = TransitionKind::Decision;
  std::string collection = "random";  // recorded in the file: "random", "train", "agent"
};

// Runs `policy` on `process` by the plan and records every transition. Throws InputError for
// a plan without a limit, or simulated hours on a task without simulated time.
TransitionDataset collect(DecisionProcess& process, DecisionPolicy& policy, const CollectionPlan& plan, const EpisodeProgress& progress = {});

// Uniformly random actions, drawn from their own stream.
class RandomDecisions final : public DecisionPolicy {
 public:
  RandomDecisions(int num_actions, std::uint64_t seed) : num_actions_(num_actions), rng_(derive_seed(seed, kRandomActionStream)) {}
  int choose(int, const std::vector<double>&, long) override { return static_cast<int>(rng_.below(static_cast<std::uint64_t>(num_actions_))); }
  static constexpr std::uint64_t kRandomActionStream = seed_streams::kRandomAction;

 private:
  int num_actions_;
  Rng rng_;
};

// Episode i starts from derive_seed(seed, kEpisodeStream, i); actions from their own stream.
TransitionDataset collect_random(Environment& env, int episodes, std::uint64_t seed, const EpisodeProgress& progress = {});

// Records a Sarsa(lambda) agent's episodes on a step-based task; it learns while recorded if
// its learning flag is on.
TransitionDataset collect_with_agent(Environment& env, SarsaLambda& agent, int episodes, std::uint64_t seed, const EpisodeProgress& progress = {});

}  // namespace game
