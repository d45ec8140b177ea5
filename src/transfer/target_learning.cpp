#include "transfer/target_learning.h"

#include <fmt/format.h>

#include "rl/episode_runner.h"
#include "rl/learning_curve.h"
#include "util/errors.h"
#include "util/random.h"

namespace game {

TargetLearningResult learn_target(Environment& env, const TargetLearningSpec& spec, const TargetStart* start, std::uint64_t seed) {
  if (spec.window < 1 || spec.max_episodes < 1 || spec.min_episodes > spec.max_episodes)
    throw InputError(fmt::format("target learning: need 1 <= window, 1 <= max_episodes and min_episodes <= max_episodes (got {}, {}, {})",
                                 spec.window, spec.max_episodes, spec.min_episodes));
  SarsaLambda agent(std::shared_ptr<const TileCoder>(make_tile_coder(spec.tile_coding)), env.num_actions(), spec.sarsa,
                    derive_seed(seed, kAgentStream));
  if (start) start->apply({&agent}, seed);
  TargetLearningResult result;
  std::vector<EpisodeResult> episodes;
  for (int i = 0; i < spec.max_episodes; ++i) {
    episodes.push_back(run_episode(env, agent, derive_seed(seed, kEpisodeStream, static_cast<std::uint64_t>(i))));
    result.steps.push_back(episodes.back().steps);
    if (!result.episodes_to_threshold) {
      result.steps_to_threshold += episodes.back().steps;
      if (episodes.size() >= static_cast<std::size_t>(spec.window) &&
          mean_steps(episodes, episodes.size(), static_cast<std::size_t>(spec.window)) <= spec.threshold_steps)
        result.episodes_to_threshold = i + 1;
    }
    if (result.episodes_to_threshold && i + 1 >= spec.min_episodes) break;
  }
  return result;
}

}  // namespace game
