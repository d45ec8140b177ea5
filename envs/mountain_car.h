#pragma once
// Mountain Car as one car on N independent axes (Moore 1990; Singh & Sutton 1996).
//
// Per axis i, each step (gym 0.26 MountainCar-v0, in double precision):
//   v_i += force_i * 0.001 - 0.0025 * cos(3 x_i);  v_i clipped to [-0.07, 0.07]
//   x_i += v_i;                                     x_i clipped to [-1.2, 0.6]
//   if x_i == -1.2 and v_i < 0: v_i = 0             (the left wall is inelastic)
// Reward -1 per step. Start: x_i uniform in [-0.6, -0.4], v_i = 0.
//
// MC2D (1 axis) is gym's MountainCar-v0: actions Left, Neutral, Right (force -1, 0, +1), goal
// x >= 0.5 and v >= 0. MC3D (2 axes) is the rl-library's Mountain Car 3D: actions Neutral,
// West (x-), East (x+), South (y-), North (y+), goal x >= 0.5 and y >= 0.5.
// Gym keeps its state in float64 and returns a float32 copy; we return the float64 state.

#include <optional>

#include "envs/environment.h"
#include "util/random.h"

namespace game {

struct MountainCarConfig {
  int axes = 1;          // 1 = MC2D, 2 = MC3D
  int max_steps = 5000;  // episode cap: truncated after this many steps
  // Goal also requires every velocity >= this (gym's goal_velocity); nullopt = position only.
  std::optional<double> goal_velocity = 0.0;

  static MountainCarConfig mc2d() { return {1, 5000, 0.0}; }
  static MountainCarConfig mc3d() { return {2, 5000, std::nullopt}; }
};

class MountainCar final : public Environment {
 public:
  // Physical constants (unitless, per step), as in gym 0.26.
  static constexpr double kMinPosition = -1.2;
  static constexpr double kMaxPosition = 0.6;
  static constexpr double kMaxSpeed = 0.07;
  static constexpr double kGoalPosition = 0.5;
  static constexpr double kForce = 0.001;
  static constexpr double kGravity = 0.0025;
  static constexpr double kStartLow = -0.6;
  static constexpr double kStartHigh = -0.4;

  explicit MountainCar(const MountainCarConfig& config);

  const TaskSpec& spec() const override { return spec_; }
  std::vector<double> reset(std::uint64_t seed) override;
  std::vector<double> reset_to(const std::vector<double>& state) override;
  void step_into(int action, StepResult& out) override;

  // State layout: (x, x_dot) for MC2D, (x, x_dot, y, y_dot) for MC3D.
  const std::vector<double>& state() const { return state_; }
  int steps() const { return steps_; }
  const MountainCarConfig& config() const { return config_; }

  // Whether `state` (this layout) is at the goal of a task configured so.
  static bool is_goal(const MountainCarConfig& config, const double* state);

 private:
  bool at_goal() const { return is_goal(config_, state_.data()); }

  MountainCarConfig config_;
  TaskSpec spec_;
  std::vector<std::vector<int>> forces_;  // forces_[action][axis] in {-1, 0, +1}
  std::vector<double> state_;
  int steps_ = 0;
};

}  // namespace game
