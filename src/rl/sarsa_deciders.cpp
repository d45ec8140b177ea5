#include "rl/sarsa_deciders.h"

#include <fmt/format.h>

#include "util/errors.h"
#include "util/random.h"

namespace game {

SarsaDeciders::SarsaDeciders(const DecisionProcess& process, const TileCodingSpec& tiles, const SarsaSettings& settings, bool shared,
                             std::uint64_t seed)
    : task_(process.spec()), reward_per_step_(process.reward_per_step()), shared_(shared) {
  if (tiles.num_variables() != task_.num_state_variables())
    throw InputError(
        fmt::format("deciders: tile coding has {} variables, {} has {}", tiles.num_variables(), task_.name, task_.num_state_variables()));
  const int deciders = process.num_deciders();
  std::shared_ptr<const TileCoder> coder(make_tile_coder(tiles));
  if (!shared) {
    for (int k = 0; k < deciders; ++k)
      agents_.push_back(std::make_unique<SarsaLambda>(coder, task_.num_actions(), settings, derive_seed(seed, static_cast<std::uint64_t>(k))));
  } else {
    agents_.push_back(std::make_unique<SarsaLambda>(coder, task_.num_actions(), settings, derive_seed(seed, 0)));
    add_sharing_deciders(deciders, seed);
  }
  last_decision_.assign(static_cast<std::size_t>(deciders), -1);
}

SarsaDeciders::SarsaDeciders(const DecisionProcess& process, std::vector<std::unique_ptr<SarsaLambda>> agents, std::uint64_t seed)
    : task_(process.spec()), reward_per_step_(process.reward_per_step()), shared_(agents.size() == 1) {
  const int deciders = process.num_deciders();
  if (agents.size() != 1 && agents.size() != static_cast<std::size_t>(deciders))
    throw InputError(fmt::format("deciders: {} weight sets for {} deciders (give 1 to share, or one per decider)", agents.size(), deciders));
  for (const auto& agent : agents)
    if (agent->num_actions() != task_.num_actions() || agent->coder().num_variables() != task_.num_state_variables())
      throw InputError(fmt::format("deciders: the agent has {} actions and {} variables, {} has {} and {}", agent->num_actions(),
                                   agent->coder().num_variables(), task_.name, task_.num_actions(), task_.num_state_variables()));
  agents_ = std::move(agents);
  if (shared_) add_sharing_deciders(deciders, seed);
  last_decision_.assign(static_cast<std::size_t>(deciders), -1);
}

std::vector<const SarsaLambda*> SarsaDeciders::weight_sets() const {
  std::vector<const SarsaLambda*> sets;
  for (std::size_t k = 0; k < weight_set_count(); ++k) sets.push_back(agents_[k].get());
  return sets;
}

void SarsaDeciders::add_sharing_deciders(int deciders, std::uint64_t seed) {
  for (int k = 1; k < deciders; ++k)
    agents_.push_back(std::make_unique<SarsaLambda>(*agents_.front(), derive_seed(seed, static_cast<std::uint64_t>(k))));
}

void SarsaDeciders::begin_episode() { last_decision_.assign(last_decision_.size(), -1); }

int SarsaDeciders::choose(int decider, const std::vector<double>& state, long time) {
  const auto k = static_cast<std::size_t>(decider);
  scaled_.resize(state.size());
  task_.scale(state.data(), scaled_.data());
  SarsaLambda& agent = *agents_[k];
  ++decisions_;
  const long last = last_decision_[k];
  last_decision_[k] = time;
  if (last < 0) return agent.begin_episode(scaled_.data());
  const auto steps = static_cast<int>(time - last);
  return agent.step(reward_per_step_ * steps, scaled_.data(), steps);
}

void SarsaDeciders::end_episode(long time, bool truncated) {
  for (std::size_t k = 0; k < agents_.size(); ++k) {
    if (last_decision_[k] < 0) continue;
    if (truncated) {  // no terminal update: the decider's next episode starts afresh
      last_decision_[k] = -1;
      continue;
    }
    const auto steps = static_cast<int>(time - last_decision_[k]);
    agents_[k]->end_episode(reward_per_step_ * steps, steps);
    last_decision_[k] = -1;
  }
}

std::vector<SarsaLambda*> SarsaDeciders::mutable_weight_sets() {
  std::vector<SarsaLambda*> sets;
  for (std::size_t k = 0; k < weight_set_count(); ++k) sets.push_back(agents_[k].get());
  return sets;
}

void SarsaDeciders::set_learning(bool on) {
  for (auto& a : agents_) a->set_learning(on);
}

void SarsaDeciders::set_epsilon(double epsilon) {
  for (auto& a : agents_) a->set_epsilon(epsilon);
}

}  // namespace game
