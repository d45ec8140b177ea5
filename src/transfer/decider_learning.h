#pragma once
// Deciders learning a decision process (SarsaDeciders, one or many deciders), counted in
// simulated time, as `game agent train` runs an SMDP task and as a Keepaway transfer trial does:
// episodes from derive_seed(seed, kEpisodeStream, i) until the simulated-hours budget (or an
// episode cap) is spent, or, with a threshold, until the mean episode over the last `window`
// episodes exceeds it (the paper's 4v3 criterion: the mean hold over 1000 episodes above 9 s).
// A process whose base step is not simulated time (seconds_per_step 0) needs an episode cap.

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "envs/decision_process.h"
#include "rl/sarsa_deciders.h"

namespace game {

inline constexpr double kSecondsPerHour = 3600.0;

struct DeciderLearningSpec {
  double hours = 4.0;                       // simulated hours at most
  std::optional<long> max_episodes;         // and at most this many episodes
  std::optional<double> threshold_seconds;  // stop once the window's mean episode exceeds this
  int window = 1000;                        // episodes
};

struct DeciderLearningResult {
  std::vector<double> seconds;               // per episode
  std::vector<double> sim_hours;             // simulated hours at the end of each episode
  std::optional<double> hours_to_threshold;  // when the window first exceeded the threshold
  double simulated_hours() const { return sim_hours.empty() ? 0.0 : sim_hours.back(); }
  // Mean episode seconds over episodes [first, last).
  double mean_seconds(std::size_t first, std::size_t last) const;
};

using DeciderEpisodeDone = std::function<void(const DeciderLearningResult& so_far)>;

DeciderLearningResult learn_deciders(DecisionProcess& process, SarsaDeciders& deciders, const DeciderLearningSpec& spec, std::uint64_t seed,
                                   const DeciderEpisodeDone& on_episode = {});

}  // namespace game
