#pragma once
// One trial of learning the target task, with or without transfer: a fresh Sarsa(lambda)
// agent (weights zero), optionally started by a transfer method (transfer_method.h: its
// initial weights or the reused source values it acts on), trained until
// the moving average of steps per episode over `window` episodes is at most `threshold`
// (and for at least `min_episodes`, so learning curves have a common length), or until
// `max_episodes`.

#include <cstdint>
#include <optional>
#include <vector>

#include "envs/environment.h"
#include "rl/sarsa_lambda.h"
#include "rl/tile_coder.h"
#include "transfer/transfer_method.h"

namespace game {

struct TargetLearningSpec {
  TileCodingSpec tile_coding;
  SarsaSettings sarsa;
  double threshold_steps = 1000;
  int window = 10;
  int min_episodes = 100;
  int max_episodes = 1000;
};

struct TargetLearningResult {
  std::vector<int> steps;  // per episode
  std::optional<int> episodes_to_threshold;
  long steps_to_threshold = 0;  // environment steps until then (all of them if never)
};

// `start` (nullptr: no transfer) is applied with the trial's `seed`.
TargetLearningResult learn_target(Environment& env, const TargetLearningSpec& spec, const TargetStart* start, std::uint64_t seed);

}  // namespace game
