#pragma once
// Recording datasets by running a task: with uniformly random actions (the paper's target
// exploration: 50 MC3D episodes), with a Sarsa(lambda) agent that learns while it is recorded
// (the paper's source data: "trained the source agent and collected transitions for 100
// episodes"), or with a saved agent replayed as it is (learning off).

#include <cstdint>
#include <functional>

#include "data/transition_dataset.h"
#include "envs/environment.h"
#include "rl/sarsa_lambda.h"

namespace game {

using EpisodeProgress = std::function<void(int episode, int steps)>;

// Episode i starts from derive_seed(seed, kEpisodeStream, i); actions from their own stream.
TransitionDataset collect_random(Environment& env, int episodes, std::uint64_t seed, const EpisodeProgress& progress = {});

// Records the agent's episodes; it learns while recorded if its learning flag is on.
TransitionDataset collect_with_agent(Environment& env, SarsaLambda& agent, int episodes, std::uint64_t seed,
                                     const EpisodeProgress& progress = {});

}  // namespace game
