#include "data/dataset_arrays.h"

#include <cmath>
#include <cstring>
#include <initializer_list>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "util/errors.h"

namespace game {

namespace {

// '<' types are read with memcpy into native values: the project builds for x86-64 (simd_target.h).
static_assert(sizeof(float) == 4 && sizeof(double) == 8, "IEEE float32 and float64");

template <typename T>
T element(const ArrayView& a, std::size_t i) {
  T value;
  std::memcpy(&value, static_cast<const char*>(a.data) + i * sizeof(T), sizeof(T));
  return value;
}

// A float array's element as a double, and the bound `b` as that array's precision holds it.
double real_at(const ArrayView& a, std::size_t i) { return a.dtype == "<f4" ? element<float>(a, i) : element<double>(a, i); }
double at_precision(const ArrayView& a, double b) { return a.dtype == "<f4" ? static_cast<double>(static_cast<float>(b)) : b; }

class Checker {
 public:
  Checker(const TaskSpec& task, const std::string& origin) : task_(task), origin_(origin) {}

  [[noreturn]] void fail(const std::string& what) const { throw InputError(fmt::format("{}: {}", origin_, what)); }

  void dtype(const ArrayView& a, const char* name, std::initializer_list<const char*> allowed) const {
    for (const char* d : allowed)
      if (a.dtype == d) return;
    std::vector<std::string> quoted;
    for (const char* d : allowed) quoted.push_back(fmt::format("'{}'", d));
    fail(fmt::format("'{}' has dtype '{}', expected {}", name, a.dtype, fmt::join(quoted, " or ")));
  }

  void shape(const ArrayView& a, const char* name, const std::vector<std::int64_t>& expected) const {
    if (a.shape != expected)
      fail(
          fmt::format("'{}' has shape [{}], expected [{}] (one row per row of 'states')", name, fmt::join(a.shape, ", "), fmt::join(expected, ", ")));
  }

  // Every value of a state array finite and inside its variable's bounds.
  void states(const ArrayView& a, const char* name, std::size_t n) const {
    const auto m = static_cast<std::size_t>(task_.num_state_variables());
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < m; ++j) {
        const StateVariable& v = task_.state_variables[j];
        const double x = real_at(a, i * m + j);
        if (!std::isfinite(x)) fail(fmt::format("{}[{}] {} is {} (refused: no NaN or infinite values)", name, i, v.name, x));
        if (x < at_precision(a, v.low) || x > at_precision(a, v.high))
          fail(fmt::format("{}[{}] {} is {}, outside the task's bounds [{}, {}] (the bounds scale it to [0, 1]: give bounds that hold)", name, i,
                           v.name, x, v.low, v.high));
      }
  }

 private:
  const TaskSpec& task_;
  const std::string& origin_;
};

}  // namespace

TransitionDataset dataset_from_arrays(const TaskSpec& task, const TransitionArrays& arrays, const std::string& origin) {
  const Checker check(task, origin);
  const std::int64_t m = task.num_state_variables();
  const ArrayView& s = arrays.states;
  check.dtype(s, "states", {"<f4", "<f8"});
  if (s.shape.size() != 2 || s.shape[1] != m)
    check.fail(fmt::format("'states' has shape [{}], expected [N, {}] (N tuples of the {} state variables of task '{}')", fmt::join(s.shape, ", "), m,
                           m, task.name));
  const std::int64_t rows = s.shape[0];
  if (rows < 1) check.fail("'states' has no rows (a dataset needs at least one tuple)");
  const auto n = static_cast<std::size_t>(rows);
  check.dtype(arrays.next_states, "next_states", {"<f4", "<f8"});
  check.shape(arrays.next_states, "next_states", {rows, m});
  check.dtype(arrays.actions, "actions", {"<i8"});
  check.shape(arrays.actions, "actions", {rows});
  if (arrays.rewards) {
    check.dtype(*arrays.rewards, "rewards", {"<f4", "<f8"});
    check.shape(*arrays.rewards, "rewards", {rows});
  }
  if (arrays.terminated) {
    check.dtype(*arrays.terminated, "terminated", {"|b1"});
    check.shape(*arrays.terminated, "terminated", {rows});
  }
  check.states(s, "states", n);
  check.states(arrays.next_states, "next_states", n);

  TransitionDataset data;
  data.task = task;
  data.collection = "arrays";
  data.states.resize(n * static_cast<std::size_t>(m));
  data.next_states.resize(data.states.size());
  for (std::size_t k = 0; k < data.states.size(); ++k) {
    data.states[k] = static_cast<float>(real_at(s, k));
    data.next_states[k] = static_cast<float>(real_at(arrays.next_states, k));
  }
  data.actions.resize(n);
  data.rewards.assign(n, 0.0F);
  data.terminated.assign(n, 0);
  data.durations.assign(n, 1);
  for (std::size_t i = 0; i < n; ++i) {
    const auto action = element<std::int64_t>(arrays.actions, i);
    if (action < 0 || action >= task.num_actions())
      check.fail(fmt::format("actions[{}] = {} is out of range 0..{} ({})", i, action, task.num_actions() - 1, fmt::join(task.actions, ", ")));
    data.actions[i] = action;
    if (arrays.rewards) {
      const double reward = real_at(*arrays.rewards, i);
      if (!std::isfinite(reward)) check.fail(fmt::format("rewards[{}] is {} (refused: no NaN or infinite values)", i, reward));
      data.rewards[i] = static_cast<float>(reward);
    }
    if (arrays.terminated) {
      const auto byte = element<std::uint8_t>(*arrays.terminated, i);
      if (byte > 1) check.fail(fmt::format("terminated[{}] is the byte {}, not a bool (0 or 1)", i, byte));
      data.terminated[i] = byte;
    }
  }
  try {
    data.validate(origin);  // the loader's own checks, on what is about to be saved
  } catch (const IoError& e) {
    throw InputError(e.what());
  }
  return data;
}

}  // namespace game
