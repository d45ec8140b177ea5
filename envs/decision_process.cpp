#include "envs/decision_process.h"

namespace game {

DecisionEpisode run_decision_episode(DecisionProcess& process, DecisionPolicy& policy, std::uint64_t seed) {
  DecisionEpisode result;
  policy.begin_episode();
  process.reset(seed);
  while (!process.done()) {
    process.act(policy.choose(process.decider(), process.state(), process.time()));
    ++result.decisions;
  }
  result.time = process.time();
  result.truncated = process.truncated();
  policy.end_episode(result.time, result.truncated);
  result.seconds = static_cast<double>(result.time) * process.seconds_per_step();
  return result;
}

}  // namespace game
