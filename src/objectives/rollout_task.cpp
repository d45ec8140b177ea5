#include "objectives/rollout_task.h"

#include <cmath>

#include <fmt/format.h>

#include "envs/registry.h"
#include "util/errors.h"
#include "util/random.h"

namespace game {

namespace {

constexpr std::size_t kMaxFitRows = 20000;
constexpr int kFitIterations = 300;
constexpr double kFitStep = 1.0;

std::vector<std::size_t> sample_rows(std::size_t rows, std::size_t count, std::uint64_t seed) {
  std::vector<std::size_t> all(rows);
  for (std::size_t i = 0; i < rows; ++i) all[i] = i;
  if (count >= rows) return all;
  Rng rng(seed);
  for (std::size_t i = 0; i < count; ++i) std::swap(all[i], all[i + rng.below(rows - i)]);
  all.resize(count);
  return all;
}

bool continues(const TransitionDataset& d, std::size_t row) {
  if (row == 0 || d.terminated[row - 1]) return false;
  for (int j = 0; j < d.num_state_variables(); ++j)
    if (d.state(row, j) != d.next_state(row - 1, j)) return false;
  return true;
}

}  // namespace

TerminationModel declared_termination(const TaskSpec& task) {
  const TaskFamily* family = find_task_family(task.name);
  auto terminal = family ? family->terminal_test(task) : std::function<bool(const double*)>{};
  if (!terminal) return {};
  // The rollout's states are scaled to [0, 1] by the declared bounds; the task tests raw ones.
  return [task, terminal](const double* scaled) {
    thread_local std::vector<double> raw;
    raw.resize(task.state_variables.size());
    for (std::size_t j = 0; j < raw.size(); ++j)
      raw[j] = task.state_variables[j].low + scaled[j] * (task.state_variables[j].high - task.state_variables[j].low);
    return terminal(raw.data()) ? 1.0 : 0.0;
  };
}

TerminationModel learned_termination(const TransitionDataset& data, std::uint64_t seed) {
  const int m = data.num_state_variables();
  const std::size_t features = 1 + 2 * static_cast<std::size_t>(m);
  const std::vector<std::size_t> rows = sample_rows(data.size(), kMaxFitRows, seed);
  if (rows.empty()) throw InputError(fmt::format("learned termination: the dataset of {} has no tuples", data.task.name));
  std::vector<double> x(rows.size() * features), y(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    double* f = &x[r * features];
    f[0] = 1;
    for (int j = 0; j < m; ++j) {
      const double s = data.task.scale(j, data.next_state(rows[r], j));
      f[1 + j] = s;
      f[1 + m + j] = s * s;
    }
    y[r] = data.terminated[rows[r]] ? 1.0 : 0.0;
  }
  std::vector<double> w(features, 0.0), gradient(features);
  for (int it = 0; it < kFitIterations; ++it) {
    std::fill(gradient.begin(), gradient.end(), 0.0);
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const double* f = &x[r * features];
      double z = 0;
      for (std::size_t k = 0; k < features; ++k) z += w[k] * f[k];
      const double error = 1.0 / (1.0 + std::exp(-z)) - y[r];
      for (std::size_t k = 0; k < features; ++k) gradient[k] += error * f[k];
    }
    for (std::size_t k = 0; k < features; ++k) w[k] -= kFitStep * gradient[k] / static_cast<double>(rows.size());
  }
  return [w, m](const double* s) {
    double z = w[0];
    for (int j = 0; j < m; ++j) z += w[1 + j] * s[j] + w[1 + m + j] * s[j] * s[j];
    return 1.0 / (1.0 + std::exp(-z));
  };
}

RolloutTask rollout_task(const TransitionDataset& target, std::size_t max_starts, int horizon, std::uint64_t seed) {
  if (target.size() == 0) throw InputError(fmt::format("model rollout: the target dataset ({}) has no tuples", target.task.name));
  RolloutTask task;
  task.variables = target.num_state_variables();
  task.actions = target.task.num_actions();
  task.horizon = horizon;
  double reward = 0;
  for (float r : target.rewards) reward += r;
  task.reward = reward / static_cast<double>(target.size());
  task.termination = declared_termination(target.task);
  if (!task.termination) task.termination = learned_termination(target, seed);
  std::vector<std::size_t> starts;
  for (std::size_t row = 0; row < target.size(); ++row)
    if (!continues(target, row)) starts.push_back(row);
  if (starts.size() * 5 > target.size()) starts = sample_rows(target.size(), max_starts, seed);
  const std::size_t n = std::min(max_starts, starts.size());
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t row = starts[k * starts.size() / n];
    for (int j = 0; j < task.variables; ++j) task.starts.push_back(target.task.scale(j, target.state(row, j)));
  }
  return task;
}

}  // namespace game
