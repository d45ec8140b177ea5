#include "data/dataset_tensors.h"

namespace game {

namespace {

torch::Tensor scaled(const std::vector<float>& raw, const TaskSpec& task) {
  const auto m = task.num_state_variables();
  const auto n = static_cast<std::int64_t>(raw.size()) / m;
  torch::Tensor low = torch::empty({m}, torch::kFloat64), span = torch::empty({m}, torch::kFloat64);
  for (int j = 0; j < m; ++j) {
    low[j] = task.state_variables[static_cast<std::size_t>(j)].low;
    span[j] = task.state_variables[static_cast<std::size_t>(j)].high - task.state_variables[static_cast<std::size_t>(j)].low;
  }
  const torch::Tensor values = torch::from_blob(const_cast<float*>(raw.data()), {n, m}, torch::kFloat32).to(torch::kFloat64);
  return ((values - low) / span).to(torch::kFloat32);
}

}  // namespace

ScaledTransitions scaled_transitions(const TransitionDataset& data) {
  ScaledTransitions out;
  out.states = scaled(data.states, data.task);
  out.next_states = scaled(data.next_states, data.task);
  out.actions = torch::from_blob(const_cast<std::int64_t*>(data.actions.data()), {static_cast<std::int64_t>(data.size())}, torch::kInt64).clone();
  return out;
}

}  // namespace game
