#pragma once
// A step-based environment (Mountain Car) as a decision process: one decider, a decision
// every step, each step one base step.

#include <memory>

#include "envs/decision_process.h"

namespace game {

class MdpDecisionProcess final : public DecisionProcess {
 public:
  explicit MdpDecisionProcess(std::unique_ptr<Environment> env);
  // Borrows `env`, which must outlive this.
  explicit MdpDecisionProcess(Environment& env) : env_(&env) {}

  const TaskSpec& spec() const override { return env_->spec(); }
  const char* kind() const override { return "mdp"; }
  const char* time_unit() const override { return "step"; }
  double seconds_per_step() const override { return 0.0; }
  double reward_per_step() const override { return -1.0; }
  int num_deciders() const override { return 1; }

  void reset(std::uint64_t seed) override;
  bool done() const override { return done_; }
  bool truncated() const override { return step_.truncated && !step_.terminated; }
  int decider() const override { return done_ ? -1 : 0; }
  const std::vector<double>& state() const override { return state_; }
  void observe(int, std::vector<double>& out) const override { out = state_; }
  void act(int action) override;
  long time() const override { return time_; }
  void set_base_step_observer(BaseStepObserver observer) override { observer_ = std::move(observer); }

  Environment& environment() { return *env_; }

 private:
  std::unique_ptr<Environment> owned_;
  Environment* env_ = nullptr;
  std::vector<double> state_;
  StepResult step_;
  bool done_ = true;
  long time_ = 0;
  BaseStepObserver observer_;
};

}  // namespace game
