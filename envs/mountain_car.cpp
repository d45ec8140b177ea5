#include "envs/mountain_car.h"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>

#include "util/errors.h"

namespace game {

namespace {

TaskSpec mountain_car_spec(int axes) {
  TaskSpec spec;
  const char* axis_names[] = {"x", "y"};
  spec.name = axes == 1 ? "mc2d" : "mc3d";
  for (int i = 0; i < axes; ++i) {
    spec.state_variables.push_back({axis_names[i], MountainCar::kMinPosition, MountainCar::kMaxPosition});
    spec.state_variables.push_back({std::string(axis_names[i]) + "_dot", -MountainCar::kMaxSpeed, MountainCar::kMaxSpeed});
  }
  spec.actions =
      axes == 1 ? std::vector<std::string>{"Left", "Neutral", "Right"} : std::vector<std::string>{"Neutral", "West", "East", "South", "North"};
  return spec;
}

std::vector<std::vector<int>> mountain_car_forces(int axes) {
  if (axes == 1) return {{-1}, {0}, {1}};
  return {{0, 0}, {-1, 0}, {1, 0}, {0, -1}, {0, 1}};
}

}  // namespace

MountainCar::MountainCar(const MountainCarConfig& config) : config_(config), spec_(), forces_(), state_() {
  if (config.axes != 1 && config.axes != 2) throw InputError(fmt::format("mountain car: axes must be 1 (mc2d) or 2 (mc3d), got {}", config.axes));
  if (config.max_steps < 1) throw InputError(fmt::format("mountain car: max_steps must be >= 1, got {}", config.max_steps));
  spec_ = mountain_car_spec(config.axes);
  forces_ = mountain_car_forces(config.axes);
  state_.assign(2 * static_cast<std::size_t>(config.axes), 0.0);
}

std::vector<double> MountainCar::reset(std::uint64_t seed) {
  Rng rng(seed);
  for (int i = 0; i < config_.axes; ++i) {
    state_[2 * i] = rng.uniform(kStartLow, kStartHigh);
    state_[2 * i + 1] = 0.0;
  }
  steps_ = 0;
  return state_;
}

std::vector<double> MountainCar::reset_to(const std::vector<double>& state) {
  if (state.size() != state_.size())
    throw InputError(fmt::format("{}: start state needs {} values, got {}", spec_.name, state_.size(), state.size()));
  for (std::size_t j = 0; j < state.size(); ++j) {
    const auto& variable = spec_.state_variables[j];
    if (!(state[j] >= variable.low && state[j] <= variable.high))
      throw InputError(fmt::format("{}: start {} = {} is outside [{}, {}]", spec_.name, variable.name, state[j], variable.low, variable.high));
  }
  state_ = state;
  steps_ = 0;
  return state_;
}

bool MountainCar::is_goal(const MountainCarConfig& config, const double* state) {
  for (int i = 0; i < config.axes; ++i) {
    if (state[2 * i] < kGoalPosition) return false;
    if (config.goal_velocity && state[2 * i + 1] < *config.goal_velocity) return false;
  }
  return true;
}

void MountainCar::step_into(int action, StepResult& out) {
  if (action < 0 || action >= static_cast<int>(forces_.size()))
    throw InputError(fmt::format("{}: action {} out of range 0..{}", spec_.name, action, forces_.size() - 1));
  const auto& force = forces_[static_cast<std::size_t>(action)];
  for (int i = 0; i < config_.axes; ++i) {
    double& x = state_[2 * i];
    double& v = state_[2 * i + 1];
    v += force[static_cast<std::size_t>(i)] * kForce + std::cos(3 * x) * (-kGravity);
    v = std::clamp(v, -kMaxSpeed, kMaxSpeed);
    x += v;
    x = std::clamp(x, kMinPosition, kMaxPosition);
    if (x == kMinPosition && v < 0) v = 0;
  }
  ++steps_;
  out.observation = state_;
  out.reward = -1.0;
  out.terminated = at_goal();
  out.truncated = !out.terminated && steps_ >= config_.max_steps;
}

}  // namespace game
