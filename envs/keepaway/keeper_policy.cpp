#include "envs/keepaway/keeper_policy.h"

#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "util/errors.h"

namespace game::keepaway {

int HandCodedKeeper::choose(int, const std::vector<double>& state, long) {
  if (static_cast<int>(state.size()) != layout_.size())
    throw InputError(fmt::format("the hand-coded keeper of {} vs {} reads a state of {} variables, got {}", layout_.keepers, layout_.takers,
                                 layout_.size(), state.size()));
  for (std::size_t i = 0; i < state.size(); ++i)
    if (!std::isfinite(state[i])) throw InputError(fmt::format("the hand-coded keeper's state variable {} is {}, not a number", i, state[i]));
  auto at = [&](int index) { return state[static_cast<std::size_t>(index)]; };
  if (at(layout_.dist_k1_taker(1)) > kSafeDistance) return 0;
  int best = 0;
  double best_score = kHoldScore;
  for (int i = 2; i <= layout_.keepers; ++i) {
    const double score = 4.0 * at(layout_.min_dist_keeper_takers(i)) + at(layout_.min_angle_keeper_takers(i));
    if (score > best_score) {
      best_score = score;
      best = i - 1;
    }
  }
  return best;
}

std::vector<std::string> fixed_policy_names() { return {"handcoded", "random", "hold"}; }

std::unique_ptr<KeeperPolicy> make_fixed_policy(const std::string& name, const KeepawaySmdp& task, std::uint64_t seed) {
  if (name == "random") return std::make_unique<UniformRandomPolicy>(task.spec().num_actions(), seed);
  if (name == "hold") return std::make_unique<AlwaysHoldKeeper>();
  if (name == "handcoded") return std::make_unique<HandCodedKeeper>(task.layout());
  throw InputError(fmt::format("unknown keeper policy '{}' (known: {})", name, fmt::join(fixed_policy_names(), ", ")));
}

KeepawayEpisode run_keepaway_episode(KeepawayDecisionProcess& process, KeeperPolicy& policy, std::uint64_t seed) {
  const DecisionEpisode episode = run_decision_episode(process, policy, seed);
  return {episode.time, episode.seconds, episode.decisions, process.smdp().end()};
}

}  // namespace game::keepaway
