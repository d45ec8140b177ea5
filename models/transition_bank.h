#pragma once
// All v x m transition networks of a task: network (a, j) maps the m scaled state variables
// to the scaled value of variable j after action a. Networks of one architecture share a
// StackedMlp (a group), so a prediction is a few batched matmuls per group.

#include <vector>

#include <torch/types.h>

#include "envs/environment.h"
#include "models/stacked_mlp.h"

namespace game {

struct BankGroup {
  StackedMlp networks;
  std::vector<int> outputs;  // row k predicts output a * m + j
};

class TransitionBank {
 public:
  TransitionBank() = default;
  // Throws IoError naming `origin` unless every (action, variable) has exactly one network
  // whose input width is m.
  TransitionBank(TaskSpec task, std::vector<BankGroup> groups, const std::string& origin = "transition bank");

  const TaskSpec& task() const { return task_; }
  const std::vector<BankGroup>& groups() const { return groups_; }
  int num_actions() const { return task_.num_actions(); }
  int num_state_variables() const { return task_.num_state_variables(); }
  // Group and row of network (action, variable).
  std::pair<int, int> locate(int action, int variable) const;

  // states: [B, m] scaled -> [v, B, m]: every network's prediction, in bounded chunks of
  // samples so intermediates stay in cache.
  torch::Tensor predict(const torch::Tensor& states) const;
  // The same, laid out by network: [v * m, B], row a * m + j (no transposing copy).
  torch::Tensor predict_by_network(const torch::Tensor& states) const;
  // Only the m networks of one action: [B, m] -> [m, B], row j.
  torch::Tensor predict_action(int action, const torch::Tensor& states) const;

  static constexpr std::int64_t kChunk = 4096;

 private:
  TaskSpec task_;
  std::vector<BankGroup> groups_;
  std::vector<torch::Tensor> output_index_;    // per group, [K] int64
  std::vector<std::pair<int, int>> location_;  // output -> (group, row)
  // Per action, that action's networks of each group, and the variables they predict.
  struct ActionSlice {
    StackedMlp networks;
    torch::Tensor variables;  // [K] int64
  };
  std::vector<std::vector<ActionSlice>> action_slices_;
};

}  // namespace game
