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

std::vector<double> MappedFitness::block_errors(const std::vector<int>& state, int target_action, int source_action) const {
  torch::NoGradGuard no_grad;
  const int m = space_.target_variables;
  std::vector<double> sums(static_cast<std::size_t>(m), 0.0);
  const std::int64_t start = block_start_[static_cast<std::size_t>(source_action)], count = source_tuples(source_action);
  if (count == 0) return sums;
  const torch::Tensor columns = torch::tensor(std::vector<std::int64_t>(state.begin(), state.end()), torch::kInt64);
  const torch::Tensor inputs = states_.narrow(0, start, count).index_select(1, columns);        // [n_b, m]
  const torch::Tensor labels = next_states_.narrow(0, start, count).index_select(1, columns).t();  // [m, n_b]
  const torch::Tensor squared = (bank_.predict_action(target_action, inputs) - labels).square_();
  const torch::Tensor total = squared.sum(1, false, torch::kFloat64).contiguous();
  std::copy(total.data_ptr<double>(), total.data_ptr<double>() + m, sums.begin());
  return sums;
}

const ErrorTable& MappedFitness::table_with(const std::vector<int>& state, int target_action, int source_action) {
  const std::string id = IntertaskMapping{state, {}}.state_id();
  auto found = cache_.find(id);
  if (found == cache_.end()) {
    IntertaskMapping{state, std::vector<int>(static_cast<std::size_t>(space_.target_actions), 0)}.validate(space_);
    ErrorTable table;
    table.v = space_.target_actions;
    table.u = space_.source_actions;
    table.m = space_.target_variables;
    table.sse.assign(static_cast<std::size_t>(table.v * table.u * table.m), 0.0);
    table.computed.assign(static_cast<std::size_t>(table.v * table.u), 0);
    found = cache_.emplace(id, std::move(table)).first;
  }
  ErrorTable& table = found->second;
  const auto block = static_cast<std::size_t>(target_action * table.u + source_action);
  if (!table.computed[block]) {
    const auto sums = block_errors(state, target_action, source_action);
    std::copy(sums.begin(), sums.end(), table.sse.begin() + static_cast<std::ptrdiff_t>(block * static_cast<std::size_t>(table.m)));
    table.computed[block] = 1;
    ++misses_;
  }
  return table;
}

double MappedFitness::action_score(const std::vector<int>& state, int target_action, int source_action) {
  if (target_action < 0 || target_action >= space_.target_actions || source_action < 0 || source_action >= space_.source_actions)
    throw InputError(fmt::format("fitness: action pair ({}, {}) is out of range", target_action, source_action));
  const ErrorTable& table = table_with(state, target_action, source_action);
  const long n = source_tuples(source_action);
  double score = 0;
  for (int j = 0; j < table.m; ++j) score += 1.0 - (n > 0 ? table.sum(target_action, source_action, j) / static_cast<double>(n) : 1.0);
  return score / table.m;
}

double MappedFitness::fitness_uncached(const IntertaskMapping& mapping) const {
  mapping.validate(space_);
  double total = 0;
  const int m = space_.target_variables;
  for (int a = 0; a < space_.target_actions; ++a) {
    const int b = mapping.action[static_cast<std::size_t>(a)];
    const long n = source_tuples(b);
    const auto sums = block_errors(mapping.state, a, b);
    for (int j = 0; j < m; ++j) total += 1.0 - (n > 0 ? sums[static_cast<std::size_t>(j)] / static_cast<double>(n) : 1.0);
  }
  return total / (space_.target_actions * m);
}

std::vector<PairError> MappedFitness::pairs(const IntertaskMapping& mapping) {
  mapping.validate(space_);
  std::vector<PairError> out;
  for (int a = 0; a < space_.target_actions; ++a) {
    const int b = mapping.action[static_cast<std::size_t>(a)];
    const ErrorTable& table = table_with(mapping.state, a, b);
    const long n = source_tuples(b);
    for (int j = 0; j < table.m; ++j) out.push_back({a, j, n > 0 ? table.sum(a, b, j) / static_cast<double>(n) : 1.0, n});
  }
  return out;
}

}  // namespace game
