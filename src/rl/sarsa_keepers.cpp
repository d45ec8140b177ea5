#include "rl/sarsa_keepers.h"

#include <fmt/format.h>

#include "util/errors.h"
#include "util/random.h"

namespace game {

SarsaKeepers::SarsaKeepers(const TaskSpec& task, int keepers, const TileCodingSpec& tiles, const SarsaSettings& settings, bool shared,
                           std::uint64_t seed)
    : task_(task), shared_(shared) {
  if (tiles.num_variables() != task.num_state_variables())
    throw InputError(fmt::format("keepers: tile coding has {} variables, {} has {}", tiles.num_variables(), task.name, task.num_state_variables()));
  std::shared_ptr<const TileCoder> coder(make_tile_coder(tiles));
  if (!shared) {
    for (int k = 0; k < keepers; ++k)
      agents_.push_back(std::make_unique<SarsaLambda>(coder, task.num_actions(), settings, derive_seed(seed, static_cast<std::uint64_t>(k))));
  } else {
    agents_.push_back(std::make_unique<SarsaLambda>(coder, task.num_actions(), settings, derive_seed(seed, 0)));
    add_sharing_keepers(keepers, seed);
  }
  last_decision_.assign(static_cast<std::size_t>(keepers), -1);
}

SarsaKeepers::SarsaKeepers(const TaskSpec& task, int keepers, std::vector<std::unique_ptr<SarsaLambda>> agents, std::uint64_t seed)
    : task_(task), shared_(agents.size() == 1) {
  if (agents.size() != 1 && agents.size() != static_cast<std::size_t>(keepers))
    throw InputError(fmt::format("keepers: {} weight sets for {} keepers (give 1 to share, or one per keeper)", agents.size(), keepers));
  for (const auto& agent : agents)
    if (agent->num_actions() != task.num_actions() || agent->coder().num_variables() != task.num_state_variables())
      throw InputError(fmt::format("keepers: the agent has {} actions and {} variables, {} has {} and {}", agent->num_actions(),
                                   agent->coder().num_variables(), task.name, task.num_actions(), task.num_state_variables()));
  agents_ = std::move(agents);
  if (shared_) add_sharing_keepers(keepers, seed);
  last_decision_.assign(static_cast<std::size_t>(keepers), -1);
}

std::vector<const SarsaLambda*> SarsaKeepers::weight_sets() const {
  std::vector<const SarsaLambda*> sets;
  for (std::size_t k = 0; k < weight_set_count(); ++k) sets.push_back(agents_[k].get());
  return sets;
}

void SarsaKeepers::add_sharing_keepers(int keepers, std::uint64_t seed) {
  for (int k = 1; k < keepers; ++k)
    agents_.push_back(std::make_unique<SarsaLambda>(*agents_.front(), derive_seed(seed, static_cast<std::uint64_t>(k))));
}

void SarsaKeepers::begin_episode() { last_decision_.assign(last_decision_.size(), -1); }

int SarsaKeepers::choose(int keeper, const std::vector<double>& state, long cycle) {
  const auto k = static_cast<std::size_t>(keeper);
  scaled_.resize(state.size());
  task_.scale(state.data(), scaled_.data());
  SarsaLambda& agent = *agents_[k];
  ++decisions_;
  const long last = last_decision_[k];
  last_decision_[k] = cycle;
  if (last < 0) return agent.begin_episode(scaled_.data());
  const auto cycles = static_cast<int>(cycle - last);
  return agent.step(static_cast<double>(cycles), scaled_.data(), cycles);
}

void SarsaKeepers::end_episode(long cycle, bool truncated) {
  for (std::size_t k = 0; k < agents_.size(); ++k) {
    if (last_decision_[k] < 0) continue;
    if (truncated) {  // no terminal update: the keeper's next episode starts afresh
      last_decision_[k] = -1;
      continue;
    }
    const auto cycles = static_cast<int>(cycle - last_decision_[k]);
    agents_[k]->end_episode(static_cast<double>(cycles), cycles);
    last_decision_[k] = -1;
  }
}

std::vector<SarsaLambda*> SarsaKeepers::mutable_weight_sets() {
  std::vector<SarsaLambda*> sets;
  for (std::size_t k = 0; k < weight_set_count(); ++k) sets.push_back(agents_[k].get());
  return sets;
}

void SarsaKeepers::set_learning(bool on) {
  for (auto& a : agents_) a->set_learning(on);
}

void SarsaKeepers::set_epsilon(double epsilon) {
  for (auto& a : agents_) a->set_epsilon(epsilon);
}

}  // namespace game
