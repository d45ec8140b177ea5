#pragma once
// The environment interface, in the spirit of Gymnasium: reset(seed) gives the first
// observation, step(action) gives observation, reward, terminated, truncated. Every
// environment declares its state variables (name and bounds) and its action names; those
// bounds are what scales a variable to [0, 1] for tile coding, networks and fitness.

#include <cstdint>
#include <string>
#include <vector>

namespace game {

struct StateVariable {
  std::string name;
  double low = 0.0;
  double high = 1.0;
};

// What a task looks like from outside: the metadata `game env info` prints and that datasets,
// agents and models carry so a loader can check they belong together.
struct TaskSpec {
  std::string name;
  std::vector<StateVariable> state_variables;
  std::vector<std::string> actions;

  int num_state_variables() const { return static_cast<int>(state_variables.size()); }
  int num_actions() const { return static_cast<int>(actions.size()); }

  // Min-max scaling of variable `j` to [0, 1] by the declared bounds (not clamped).
  double scale(int j, double value) const {
    const auto& v = state_variables[static_cast<std::size_t>(j)];
    return (value - v.low) / (v.high - v.low);
  }
  void scale(const double* raw, double* scaled) const {
    for (int j = 0; j < num_state_variables(); ++j) scaled[j] = scale(j, raw[j]);
  }
  std::vector<double> scaled(const std::vector<double>& raw) const {
    std::vector<double> out(raw.size());
    scale(raw.data(), out.data());
    return out;
  }
  // Index of the action called `name`, or -1.
  int action_index(const std::string& name) const;

  bool operator==(const TaskSpec& other) const;
  bool operator!=(const TaskSpec& other) const { return !(*this == other); }
  // The first way this task differs from `other`, for messages ("variable 'x' bounds [-1.2,
  // 0.6] vs [-1.5, 0.6]": two files of one task name can still differ); "" when equal.
  std::string difference(const TaskSpec& other) const;
};

struct StepResult {
  std::vector<double> observation;
  double reward = 0.0;
  bool terminated = false;  // reached a terminal state of the MDP
  bool truncated = false;   // stopped by the step limit; not terminal
};

class Environment {
 public:
  virtual ~Environment() = default;

  virtual const TaskSpec& spec() const = 0;

  // Starts an episode from the environment's start distribution, drawn with `seed`.
  virtual std::vector<double> reset(std::uint64_t seed) = 0;
  // Starts an episode from a given state; throws InputError if the state is not allowed.
  virtual std::vector<double> reset_to(const std::vector<double>& state) = 0;

  // Advances one step, writing into `out` (reusing its storage: the hot path allocates nothing).
  // Throws InputError for an action out of range.
  virtual void step_into(int action, StepResult& out) = 0;

  StepResult step(int action) {
    StepResult result;
    step_into(action, result);
    return result;
  }

  int num_actions() const { return spec().num_actions(); }
  int num_state_variables() const { return spec().num_state_variables(); }
};

}  // namespace game
