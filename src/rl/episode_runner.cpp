#include "rl/episode_runner.h"

namespace game {

EpisodeResult run_episode(Environment& env, SarsaLambda& agent, std::uint64_t seed, const TransitionObserver& observe,
                          const std::vector<double>* start) {
  const TaskSpec& spec = env.spec();
  std::vector<double> state = start ? env.reset_to(*start) : env.reset(seed);
  std::vector<double> scaled(state.size());
  spec.scale(state.data(), scaled.data());

  EpisodeResult result;
  StepResult step;
  int action = agent.begin_episode(scaled.data());
  while (true) {
    env.step_into(action, step);
    ++result.steps;
    result.total_reward += step.reward;
    if (observe) observe(state, action, step.reward, step.observation, step.terminated);
    if (step.terminated) {
      agent.end_episode(step.reward);
      result.terminated = true;
      return result;
    }
    spec.scale(step.observation.data(), scaled.data());
    // A truncated episode still bootstraps from its last state: the limit is not terminal.
    action = agent.step(step.reward, scaled.data());
    if (step.truncated) return result;
    if (observe) state = step.observation;
  }
}

std::vector<EpisodeResult> train_agent(Environment& env, SarsaLambda& agent, int episodes, std::uint64_t seed,
                                       const std::function<void(int, const EpisodeResult&)>& on_episode, const TransitionObserver& observe) {
  std::vector<EpisodeResult> results;
  results.reserve(static_cast<std::size_t>(episodes));
  for (int i = 0; i < episodes; ++i) {
    results.push_back(run_episode(env, agent, derive_seed(seed, kEpisodeStream, static_cast<std::uint64_t>(i)), observe));
    if (on_episode) on_episode(i, results.back());
  }
  return results;
}

}  // namespace game
