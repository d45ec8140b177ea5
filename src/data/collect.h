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
  long first_episode = 0;             // the index of the first episode run (a part of a larger plan)
};

// An empty dataset of `task` with the plan's metadata (seed, collection, transition kind): what
// collect() fills.
TransitionDataset dataset_of(const TaskSpec& task, const CollectionPlan& plan);

// Runs `policy` on `process` by the plan and records every transition. Throws InputError for
// a plan without a limit, or simulated hours on a task without simulated time.
TransitionDataset collect(DecisionProcess& process, DecisionPolicy& policy, const CollectionPlan& plan, const EpisodeProgress& progress = {});

// Uniformly random actions. Episode k (counted by begin_episode from `first_episode`) draws
// them from its own stream, derive_seed(seed, kRandomActionStream, k), so the episodes of a
// random exploration are independent work: any split of them, collected apart and joined in
// order, gives the same rows (collect_in_parts).
class RandomDecisions final : public DecisionPolicy {
 public:
  RandomDecisions(int num_actions, std::uint64_t seed, long first_episode = 0)
      : num_actions_(num_actions), seed_(seed), next_episode_(first_episode), rng_(derive_seed(seed, kRandomActionStream)) {}
  void begin_episode() override { rng_ = Rng(derive_seed(seed_, kRandomActionStream, static_cast<std::uint64_t>(next_episode_++))); }
  int choose(int, const std::vector<double>&, long) override { return static_cast<int>(rng_.below(static_cast<std::uint64_t>(num_actions_))); }
  static constexpr std::uint64_t kRandomActionStream = seed_streams::kRandomAction;

 private:
  int num_actions_;
  std::uint64_t seed_;
  long next_episode_;
  Rng rng_;
};

// A random exploration of `plan.episodes` episodes (no hours budget) as parts of at most
// `per_part` episodes: what part k collects (collect_part) on any thread or rank, joined in
// order (join_parts), equals collect() of the whole plan with RandomDecisions, row for row.
long exploration_parts(const CollectionPlan& plan, long per_part);
TransitionDataset collect_part(DecisionProcess& process, const CollectionPlan& plan, long per_part, long part);
TransitionDataset join_parts(const std::vector<TransitionDataset>& parts);

// Episode i starts from derive_seed(seed, kEpisodeStream, i); actions from their own stream.
TransitionDataset collect_random(Environment& env, int episodes, std::uint64_t seed, const EpisodeProgress& progress = {});

// Records a Sarsa(lambda) agent's episodes on a step-based task; it learns while recorded if
// its learning flag is on.
TransitionDataset collect_with_agent(Environment& env, SarsaLambda& agent, int episodes, std::uint64_t seed, const EpisodeProgress& progress = {});

}  // namespace game
