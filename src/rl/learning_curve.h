#pragma once
// Summaries of a learning curve (steps per episode): moving averages and the first episode
// at which the moving average reaches a threshold, the paper's "time to threshold".

#include <optional>
#include <vector>

#include "rl/episode_runner.h"

namespace game {

// Mean steps of episodes [end - window, end) (fewer at the start).
double mean_steps(const std::vector<EpisodeResult>& episodes, std::size_t end, std::size_t window);

// The first 1-based episode count k >= window at which the mean steps of episodes
// (k - window, k] is at most `threshold`; nullopt if never.
std::optional<int> episodes_to_threshold(const std::vector<EpisodeResult>& episodes, double threshold, std::size_t window = 10);

}  // namespace game
