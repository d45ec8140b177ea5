#pragma once
// Keepers learning a Keepaway task, counted in simulated time, as `game agent train` runs them
// and as a Keepaway transfer trial will: episodes from derive_seed(seed, kEpisodeStream, i)
// until the simulated-hours budget (or an episode cap) is spent, or, with a threshold, until the
// mean episode over the last `window` episodes exceeds it (the paper's 4v3 criterion: the mean
// hold over 1000 episodes above 9 s).

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "envs/keepaway/keepaway_smdp.h"
#include "rl/sarsa_keepers.h"

namespace game {

struct KeeperLearningSpec {
  double hours = 4.0;                       // simulated hours at most
  std::optional<long> max_episodes;         // and at most this many episodes
  std::optional<double> threshold_seconds;  // stop once the window's mean episode exceeds this
  int window = 1000;                        // episodes
};

struct KeeperLearningResult {
  std::vector<double> seconds;               // per episode
  std::vector<double> sim_hours;             // simulated hours at the end of each episode
  std::optional<double> hours_to_threshold;  // when the window first exceeded the threshold
  double simulated_hours() const { return sim_hours.empty() ? 0.0 : sim_hours.back(); }
  // Mean episode seconds over episodes [first, last).
  double mean_seconds(std::size_t first, std::size_t last) const;
};

using KeeperEpisodeDone = std::function<void(const KeeperLearningResult& so_far)>;

KeeperLearningResult learn_keepers(keepaway::KeepawaySmdp& task, SarsaKeepers& keepers, const KeeperLearningSpec& spec, std::uint64_t seed,
                                   const KeeperEpisodeDone& on_episode = {});

}  // namespace game
