#pragma once
// Running a Sarsa(lambda) agent in an environment, one episode or a training run of many.
// The runner scales observations by the task's bounds before the agent sees them; a
// transition observer sees raw (unscaled) states, which is what datasets record.

#include <cstdint>
#include <functional>
#include <vector>

#include "envs/environment.h"
#include "rl/sarsa_lambda.h"
#include "util/seed_streams.h"

namespace game {

struct EpisodeResult {
  int steps = 0;
  double total_reward = 0.0;
  bool terminated = false;  // reached the goal (false: truncated by the step limit)
};

using TransitionObserver =
    std::function<void(const std::vector<double>& state, int action, double reward, const std::vector<double>& next_state, bool terminated)>;

// One episode from env.reset(seed) (or from `start`, when given). The agent learns if its
// learning flag is on.
EpisodeResult run_episode(Environment& env, SarsaLambda& agent, std::uint64_t seed, const TransitionObserver& observe = {},
                          const std::vector<double>* start = nullptr);

// `episodes` episodes; episode i starts from derive_seed(seed, kEpisodeStream, i).
// `on_episode(i, result)` is called after each (for progress lines and curves).
std::vector<EpisodeResult> train_agent(Environment& env, SarsaLambda& agent, int episodes, std::uint64_t seed,
                                       const std::function<void(int, const EpisodeResult&)>& on_episode = {}, const TransitionObserver& observe = {});

inline constexpr std::uint64_t kEpisodeStream = seed_streams::kEpisode;
inline constexpr std::uint64_t kAgentStream = seed_streams::kAgent;

}  // namespace game
