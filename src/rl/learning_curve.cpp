#include "rl/learning_curve.h"

#include <algorithm>

namespace game {

double mean_steps(const std::vector<EpisodeResult>& episodes, std::size_t end, std::size_t window) {
  end = std::min(end, episodes.size());
  const std::size_t begin = end > window ? end - window : 0;
  if (end == begin) return 0.0;
  double sum = 0;
  for (std::size_t i = begin; i < end; ++i) sum += episodes[i].steps;
  return sum / static_cast<double>(end - begin);
}

std::optional<int> episodes_to_threshold(const std::vector<EpisodeResult>& episodes, double threshold, std::size_t window) {
  double sum = 0;
  for (std::size_t i = 0; i < episodes.size(); ++i) {
    sum += episodes[i].steps;
    if (i >= window) sum -= episodes[i - window].steps;
    if (i + 1 >= window && sum / static_cast<double>(window) <= threshold) return static_cast<int>(i + 1);
  }
  return std::nullopt;
}

}  // namespace game
