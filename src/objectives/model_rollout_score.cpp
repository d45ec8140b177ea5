#include "objectives/model_rollout_score.h"

#include <algorithm>

#include <fmt/format.h>

#include "util/errors.h"

namespace game {

namespace {
constexpr double kOver = 1e-9;  // P(alive) below this: the episode is over
}

RolloutResult greedy_rollouts(const RolloutTask& task, const StepModel& model, const QPrior& values) {
  const auto m = static_cast<std::size_t>(task.variables);
  if (m == 0 || task.starts.empty() || task.starts.size() % m != 0)
    throw InputError(fmt::format("model rollout: {} start values do not make states of {} variables", task.starts.size(), m));
  if (!task.termination) throw InputError("model rollout: no termination model");
  if (task.horizon < 1) throw InputError(fmt::format("model rollout: horizon must be >= 1, got {}", task.horizon));
  const std::size_t count = task.starts.size() / m;
  std::vector<double> alive(count, 1.0), returns(count, 0.0);
  RolloutResult result;
  result.steps.assign(count, 0);
  std::vector<std::size_t> live(count);
  for (std::size_t i = 0; i < count; ++i) live[i] = i;
  std::vector<double> states = task.starts, batch, next;
  std::vector<int> actions;
  std::vector<double> q(static_cast<std::size_t>(task.actions));
  for (int t = 0; t < task.horizon && !live.empty(); ++t) {
    batch.clear();
    actions.clear();
    for (std::size_t i : live) {
      const double* s = &states[i * m];
      values(s, q.data());
      actions.push_back(static_cast<int>(std::max_element(q.begin(), q.end()) - q.begin()));
      batch.insert(batch.end(), s, s + m);
    }
    model(batch, actions, next);
    std::vector<std::size_t> still;
    for (std::size_t k = 0; k < live.size(); ++k) {
      const std::size_t i = live[k];
      double* s = &states[i * m];
      for (std::size_t j = 0; j < m; ++j) s[j] = std::clamp(next[k * m + j], 0.0, 1.0);
      returns[i] += task.reward * alive[i];
      ++result.steps[i];
      alive[i] *= 1.0 - std::clamp(task.termination(s), 0.0, 1.0);
      if (alive[i] >= kOver) still.push_back(i);
    }
    live.swap(still);
  }
  double sum = 0;
  for (double r : returns) sum += r;
  result.mean_return = sum / static_cast<double>(count);
  return result;
}

ModelRolloutScore::ModelRolloutScore(MappingSpace space, RolloutTask task, StepModel model, MappingValues values)
    : MappingObjective(space, "model-rollout"), task_(std::move(task)), model_(std::move(model)), values_(std::move(values)) {}

}  // namespace game
