#include "data/collect.h"

#include "rl/episode_runner.h"
#include "util/random.h"

namespace game {

namespace {
constexpr std::uint64_t kRandomActionStream = 3;
}

TransitionDataset collect_random(Environment& env, int episodes, std::uint64_t seed, const EpisodeProgress& progress) {
  TransitionDataset data;
  data.task = env.spec();
  data.seed = seed;
  data.collection = "random";
  data.episodes = episodes;
  Rng actions(derive_seed(seed, kRandomActionStream));
  StepResult step;
  for (int i = 0; i < episodes; ++i) {
    std::vector<double> state = env.reset(derive_seed(seed, kEpisodeStream, static_cast<std::uint64_t>(i)));
    int steps = 0;
    while (true) {
      const int action = static_cast<int>(actions.below(static_cast<std::uint64_t>(env.num_actions())));
      env.step_into(action, step);
      ++steps;
      data.add(state, action, step.reward, step.observation, step.terminated);
      if (step.terminated || step.truncated) break;
      state = step.observation;
    }
    if (progress) progress(i, steps);
  }
  return data;
}

TransitionDataset collect_with_agent(Environment& env, SarsaLambda& agent, int episodes, std::uint64_t seed,
                                     const EpisodeProgress& progress) {
  TransitionDataset data;
  data.task = env.spec();
  data.seed = seed;
  data.collection = agent.learning() ? "train" : "agent";
  data.episodes = episodes;
  train_agent(
      env, agent, episodes, seed, [&](int i, const EpisodeResult& r) { if (progress) progress(i, r.steps); },
      [&](const std::vector<double>& s, int a, double r, const std::vector<double>& s2, bool terminal) { data.add(s, a, r, s2, terminal); });
  return data;
}

}  // namespace game
