#include "transfer/decider_learning.h"

#include <fmt/format.h>

#include "rl/episode_runner.h"
#include "util/errors.h"
#include "util/random.h"

namespace game {

double DeciderLearningResult::mean_seconds(std::size_t first, std::size_t last) const {
  if (last <= first) return 0.0;
  double sum = 0.0;
  for (std::size_t i = first; i < last; ++i) sum += seconds[i];
  return sum / static_cast<double>(last - first);
}

DeciderLearningResult learn_deciders(DecisionProcess& process, SarsaDeciders& deciders, const DeciderLearningSpec& spec, std::uint64_t seed,
                                     const DeciderEpisodeDone& on_episode) {
  if (!(spec.hours > 0)) throw InputError(fmt::format("the learning budget must be > 0 simulated hours, got {}", spec.hours));
  if (!(process.seconds_per_step() > 0) && !spec.max_episodes)
    throw InputError(fmt::format("{}: its {}s are not simulated time, so learning needs an episode cap", process.spec().name, process.time_unit()));
  if (spec.window < 1) throw InputError(fmt::format("the threshold window must be >= 1 episode, got {}", spec.window));
  DeciderLearningResult r;
  double simulated = 0.0, window_sum = 0.0;
  const double budget = spec.hours * kSecondsPerHour;
  while (simulated < budget && (!spec.max_episodes || static_cast<long>(r.seconds.size()) < *spec.max_episodes)) {
    const DecisionEpisode episode = run_decision_episode(process, deciders, derive_seed(seed, kEpisodeStream, r.seconds.size()));
    r.seconds.push_back(episode.seconds);
    simulated += episode.seconds;
    r.sim_hours.push_back(simulated / kSecondsPerHour);
    window_sum += episode.seconds;
    const auto n = r.seconds.size();
    if (n > static_cast<std::size_t>(spec.window)) window_sum -= r.seconds[n - 1 - static_cast<std::size_t>(spec.window)];
    if (on_episode) on_episode(r);
    if (spec.threshold_seconds && n >= static_cast<std::size_t>(spec.window) && window_sum / spec.window > *spec.threshold_seconds) {
      r.hours_to_threshold = r.sim_hours.back();
      break;
    }
  }
  return r;
}

}  // namespace game
