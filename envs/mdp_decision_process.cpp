#include "envs/mdp_decision_process.h"

#include <fmt/format.h>

#include "util/errors.h"

namespace game {

MdpDecisionProcess::MdpDecisionProcess(std::unique_ptr<Environment> env) : owned_(std::move(env)), env_(owned_.get()) {}

void MdpDecisionProcess::reset(std::uint64_t seed) {
  state_ = env_->reset(seed);
  step_ = {};
  done_ = false;
  time_ = 0;
}

void MdpDecisionProcess::act(int action) {
  if (done_) throw InputError(fmt::format("{}: act() after the episode ended", spec().name));
  env_->step_into(action, step_);
  ++time_;
  done_ = step_.terminated || step_.truncated;
  if (observer_) observer_({0, &state_, action, &step_.observation, step_.terminated});
  state_.swap(step_.observation);
}

}  // namespace game
