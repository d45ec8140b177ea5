#include "fitness/mapped_fitness.h"

#include <torch/torch.h>

#include <fmt/format.h>

#include "data/dataset_tensors.h"
#include "util/errors.h"

namespace game {

MappedFitness::MappedFitness(const TransitionBank& target_models, const TransitionDataset& source_data)
    : bank_(target_models), source_task_(source_data.task), space_(MappingSpace::between(source_data.task, target_models.task())) {
  if (source_data.size() == 0) throw InputError(fmt::format("fitness: the source dataset ({}) has no tuples", source_task_.name));
  const ScaledTransitions t = scaled_transitions(source_data);
  // Sort by source action so each action's tuples are one contiguous block.
  const torch::Tensor order = std::get<1>(t.actions.sort(/*stable=*/true, 0, false));
  states_ = t.states.index_select(0, order).contiguous();
  next_states_ = t.next_states.index_select(0, order).contiguous();
  const auto counts = source_data.action_counts();
  block_start_.push_back(0);
  for (long c : counts) block_start_.push_back(block_start_.back() + c);
}

ErrorTable MappedFitness::compute_errors(const std::vector<int>& state) const {
  torch::NoGradGuard no_grad;
  const int v = space_.target_actions, u = space_.source_actions, m = space_.target_variables;
  const torch::Tensor columns = torch::tensor(std::vector<std::int64_t>(state.begin(), state.end()), torch::kInt64);
  const torch::Tensor inputs = states_.index_select(1, columns);                 // [N, m]
  const torch::Tensor labels = next_states_.index_select(1, columns).t();        // [m, N]
  const torch::Tensor predicted = bank_.predict_by_network(inputs).view({v, m, -1});  // [v, m, N]
  const torch::Tensor squared = (predicted - labels.unsqueeze(0)).square_();
  ErrorTable table;
  table.v = v;
  table.u = u;
  table.m = m;
  table.sse.assign(static_cast<std::size_t>(v * u * m), 0.0);
  table.counts.resize(static_cast<std::size_t>(u));
  for (int b = 0; b < u; ++b) {
    const std::int64_t start = block_start_[static_cast<std::size_t>(b)], count = block_start_[static_cast<std::size_t>(b) + 1] - start;
    table.counts[static_cast<std::size_t>(b)] = count;
    if (count == 0) continue;
    const torch::Tensor sums = squared.narrow(2, start, count).sum(2, false, torch::kFloat64).contiguous();  // [v, m]
    const double* s = sums.data_ptr<double>();
    for (int a = 0; a < v; ++a)
      for (int j = 0; j < m; ++j) table.sse[(static_cast<std::size_t>(a) * u + b) * m + j] = s[a * m + j];
  }
  return table;
}

const ErrorTable& MappedFitness::errors(const std::vector<int>& state) {
  IntertaskMapping key{state, {}};
  const std::string id = key.state_id();
  auto found = cache_.find(id);
  if (found != cache_.end()) return found->second;
  IntertaskMapping probe{state, std::vector<int>(static_cast<std::size_t>(space_.target_actions), 0)};
  probe.validate(space_);
  ++misses_;
  return cache_.emplace(id, compute_errors(state)).first->second;
}

double MappedFitness::action_score(const std::vector<int>& state, int target_action, int source_action) {
  const ErrorTable& table = errors(state);
  const long n = table.counts[static_cast<std::size_t>(source_action)];
  double score = 0;
  for (int j = 0; j < table.m; ++j) score += 1.0 - (n > 0 ? table.sum(target_action, source_action, j) / static_cast<double>(n) : 1.0);
  return score / table.m;
}

std::vector<PairError> MappedFitness::pairs(const IntertaskMapping& mapping) {
  mapping.validate(space_);
  const ErrorTable& table = errors(mapping.state);
  std::vector<PairError> out;
  for (int a = 0; a < table.v; ++a) {
    const int b = mapping.action[static_cast<std::size_t>(a)];
    const long n = table.counts[static_cast<std::size_t>(b)];
    for (int j = 0; j < table.m; ++j) out.push_back({a, j, n > 0 ? table.sum(a, b, j) / static_cast<double>(n) : 1.0, n});
  }
  return out;
}

}  // namespace game
