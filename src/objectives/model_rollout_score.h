#pragma once
// The model-rollout score of a mapping: the greedy policy of the values it transfers
// (transfer/transferred_values.h) run inside a learned model of the target task (the
// transition bank is a simulator already) from start states taken from D_target, scored by the
// return the target's reward and termination give (rollout_task.h: declared where the task
// declares them, learned from D_target where it does not). A termination model gives the
// probability that an episode ends on entering a state, so the return is an expectation:
//   return = sum_t reward * P(alive before step t),  P(alive) *= 1 - p(s_t+1) after each step,
// and a rollout stops when P(alive) falls below 1e-9 (an episode certainly over: a declared
// termination stops it at once) or at `horizon` steps. Greedy ties go to the lowest action.
// The score is the mean return over the start states: higher is better.

#include <functional>
#include <vector>

#include "objectives/mapping_objective.h"
#include "objectives/transferred_value_score.h"

namespace game {

// Next scaled states [B x m] of states [B x m] under one action per row.
using StepModel = std::function<void(const std::vector<double>& states, const std::vector<int>& actions, std::vector<double>& next)>;
// The probability that an episode ends on entering a scaled state.
using TerminationModel = std::function<double(const double* scaled)>;

struct RolloutTask {
  int variables = 0, actions = 0;
  std::vector<double> starts;  // [B x variables], scaled
  double reward = -1;          // per step
  TerminationModel termination;
  int horizon = 1000;
};

struct RolloutResult {
  double mean_return = 0;
  std::vector<int> steps;  // per start state
};

// Throws InputError for a task without start states, termination or a positive horizon.
RolloutResult greedy_rollouts(const RolloutTask& task, const StepModel& model, const QPrior& values);

class ModelRolloutScore final : public MappingObjective {
 public:
  ModelRolloutScore(MappingSpace space, RolloutTask task, StepModel model, MappingValues values);
  double score(const IntertaskMapping& mapping) const override { return greedy_rollouts(task_, model_, values_(mapping)).mean_return; }
  long cost_per_mapping() const override { return static_cast<long>(task_.starts.size()) / task_.variables * task_.horizon; }
  const RolloutTask& task() const { return task_; }

 private:
  RolloutTask task_;
  StepModel model_;
  MappingValues values_;
};

}  // namespace game
