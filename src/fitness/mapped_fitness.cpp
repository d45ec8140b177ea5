#include "fitness/mapped_fitness.h"

#include <cmath>

#include <torch/torch.h>

#include <fmt/format.h>

#include "data/dataset_tensors.h"
#include "util/errors.h"
#include "util/parallel_jobs.h"

namespace game {

namespace {

// The kernel's buffers for the calling thread (fitness_batch's workers bring their own).
KernelScratch& thread_scratch() {
  thread_local KernelScratch scratch;
  return scratch;
}

}  // namespace

KernelNetwork kernel_network(const StackedMlp& stack, std::int64_t row) {
  torch::NoGradGuard no_grad;
  KernelNetwork net;
  net.activation = stack.architecture().activation;
  net.widths.push_back(stack.architecture().inputs);
  for (int h : stack.architecture().hidden) net.widths.push_back(h);
  net.widths.push_back(1);
  for (int l = 0; l < net.layers(); ++l) {
    // [in, out] -> [out][in]
    const torch::Tensor w = stack.weight(l)[row].t().contiguous(), b = stack.bias(l)[row].reshape({-1}).contiguous();
    net.weight_offset.push_back(net.weights.size());
    net.bias_offset.push_back(net.biases.size());
    net.weights.insert(net.weights.end(), w.data_ptr<float>(), w.data_ptr<float>() + w.numel());
    net.biases.insert(net.biases.end(), b.data_ptr<float>(), b.data_ptr<float>() + b.numel());
  }
  return net;
}

MappedFitness::MappedFitness(const TransitionBank& target_models, const TransitionDataset& source_data)
    : bank_(target_models), source_task_(source_data.task), space_(MappingSpace::between(source_data.task, target_models.task())) {
  if (source_data.size() == 0) throw InputError(fmt::format("fitness: the source dataset ({}) has no tuples", source_task_.name));
  const ScaledTransitions scaled = scaled_transitions(source_data);
  // Sort by source action so each action's tuples are one contiguous block.
  const torch::Tensor order = std::get<1>(scaled.actions.sort(/*stable=*/true, 0, false));
  states_ = scaled.states.index_select(0, order).contiguous();
  next_states_ = scaled.next_states.index_select(0, order).contiguous();
  const auto counts = source_data.action_counts();
  block_start_.push_back(0);
  for (long c : counts) block_start_.push_back(block_start_.back() + c);
  const int n_source = source_task_.num_state_variables();
  const float* rows = states_.data_ptr<float>();
  const float* next_rows = next_states_.data_ptr<float>();
  for (int b = 0; b < space_.source_actions; ++b) {
    const std::int64_t start = block_start_[static_cast<std::size_t>(b)], count = source_tuples(b), stride = kernel_padded(count);
    std::vector<float> columns(static_cast<std::size_t>(stride * n_source), 0.0f), next_columns(columns.size(), 0.0f);
    for (std::int64_t t = 0; t < count; ++t)
      for (int v = 0; v < n_source; ++v) {
        columns[static_cast<std::size_t>(v * stride + t)] = rows[(start + t) * n_source + v];
        next_columns[static_cast<std::size_t>(v * stride + t)] = next_rows[(start + t) * n_source + v];
      }
    columns_.push_back(std::move(columns));
    next_columns_.push_back(std::move(next_columns));
  }
  const int m = space_.target_variables;
  for (int a = 0; a < space_.target_actions; ++a)
    for (int j = 0; j < m; ++j) {
      const auto [group, row] = bank_.locate(a, j);
      networks_.push_back(kernel_network(bank_.groups()[static_cast<std::size_t>(group)].networks, row));
    }
}

void MappedFitness::check_state(const std::vector<int>& state) const {
  if (static_cast<int>(state.size()) != space_.target_variables)
    throw InputError(fmt::format("fitness: {} state genes for {} target variables", state.size(), space_.target_variables));
  for (int g : state)
    if (g < 0 || g >= space_.source_variables) throw InputError(fmt::format("fitness: state gene {} is out of range", g));
}

void MappedFitness::block_errors_into(const std::vector<int>& state, int target_action, int source_action, double* sums,
                                      KernelScratch& scratch) const {
  const int m = space_.target_variables;
  const std::int64_t count = source_tuples(source_action);
  if (count == 0) {
    std::fill(sums, sums + m, 0.0);
    return;
  }
  const auto b = static_cast<std::size_t>(source_action);
  network_errors(networks_.data() + static_cast<std::ptrdiff_t>(target_action) * m, m, state, columns_[b].data(), next_columns_[b].data(), count,
                 kernel_padded(count), sums, scratch);
  // A network whose finite but huge weights overflow on these tuples gives no fitness at all
  // (a NaN would pass through the searchers and make MASTER keep an empty mapping).
  for (int j = 0; j < m; ++j)
    if (!std::isfinite(sums[j]))
      throw InputError(fmt::format("fitness: network ({}, {}) of the models predicts a non-finite value for the source tuples of action '{}' "
                                   "(weights too large?)",
                                   bank_.task().actions[static_cast<std::size_t>(target_action)],
                                   bank_.task().state_variables[static_cast<std::size_t>(j)].name, source_task_.actions[b]));
}

std::vector<double> MappedFitness::block_errors(const std::vector<int>& state, int target_action, int source_action) const {
  check_state(state);
  if (target_action < 0 || target_action >= space_.target_actions || source_action < 0 || source_action >= space_.source_actions)
    throw InputError(fmt::format("fitness: action pair ({}, {}) is out of range", target_action, source_action));
  std::vector<double> sums(static_cast<std::size_t>(space_.target_variables), 0.0);
  block_errors_into(state, target_action, source_action, sums.data(), thread_scratch());
  return sums;
}

std::vector<double> MappedFitness::block_errors_torch(const std::vector<int>& state, int target_action, int source_action) const {
  torch::NoGradGuard no_grad;
  const int m = space_.target_variables;
  std::vector<double> sums(static_cast<std::size_t>(m), 0.0);
  const std::int64_t start = block_start_[static_cast<std::size_t>(source_action)], count = source_tuples(source_action);
  if (count == 0) return sums;
  const torch::Tensor columns = torch::tensor(std::vector<std::int64_t>(state.begin(), state.end()), torch::kInt64);
  const torch::Tensor inputs = states_.narrow(0, start, count).index_select(1, columns);           // [n_b, m]
  const torch::Tensor labels = next_states_.narrow(0, start, count).index_select(1, columns).t();  // [m, n_b]
  const torch::Tensor squared = (bank_.predict_action(target_action, inputs) - labels).square_();
  const torch::Tensor total = squared.sum(1, false, torch::kFloat64).contiguous();
  std::copy(total.data_ptr<double>(), total.data_ptr<double>() + m, sums.begin());
  return sums;
}

ErrorTable& MappedFitness::table_for(const std::vector<int>& state) {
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
  return found->second;
}

const ErrorTable& MappedFitness::table_with(const std::vector<int>& state, int target_action, int source_action) {
  ErrorTable& table = table_for(state);
  const auto block = static_cast<std::size_t>(target_action * table.u + source_action);
  if (!table.computed[block]) {
    block_errors_into(state, target_action, source_action, table.sse.data() + block * static_cast<std::size_t>(table.m), thread_scratch());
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
  thread_local std::vector<double> sums;
  sums.resize(static_cast<std::size_t>(m));
  KernelScratch& scratch = thread_scratch();
  for (int a = 0; a < space_.target_actions; ++a) {
    const int b = mapping.action[static_cast<std::size_t>(a)];
    const long n = source_tuples(b);
    block_errors_into(mapping.state, a, b, sums.data(), scratch);
    for (int j = 0; j < m; ++j) total += 1.0 - (n > 0 ? sums[static_cast<std::size_t>(j)] / static_cast<double>(n) : 1.0);
  }
  return total / (space_.target_actions * m);
}

std::vector<double> MappedFitness::fitness_batch(const std::vector<IntertaskMapping>& mappings) {
  if (threads_ <= 1 || mappings.size() < 2) return MappingFitness::fitness_batch(mappings);
  // The blocks the population needs that no table holds yet, each once, in the order a
  // sequential pass would first ask for them.
  struct Job {
    const std::vector<int>* state;
    int target_action, source_action;
    double* sums;
  };
  std::vector<Job> jobs;
  std::vector<std::pair<ErrorTable*, std::size_t>> marks;
  for (const auto& mapping : mappings) mapping.validate(space_);  // before anything is marked
  for (const auto& mapping : mappings) {
    ErrorTable& table = table_for(mapping.state);
    for (int a = 0; a < space_.target_actions; ++a) {
      const int b = mapping.action[static_cast<std::size_t>(a)];
      const auto block = static_cast<std::size_t>(a * table.u + b);
      if (table.computed[block]) continue;
      table.computed[block] = 2;  // queued
      jobs.push_back({&mapping.state, a, b, table.sse.data() + block * static_cast<std::size_t>(table.m)});
      marks.emplace_back(&table, block);
    }
  }
  if (!jobs.empty()) {
    // Tables are nodes of an unordered_map: their addresses outlive the rehashing above.
    const std::size_t workers = parallel_worker_count(jobs.size(), threads_);
    if (scratch_.size() < workers) scratch_.resize(workers);
    try {
      run_parallel_jobs(jobs.size(), threads_, [&](std::size_t i, std::size_t worker) {
        block_errors_into(*jobs[i].state, jobs[i].target_action, jobs[i].source_action, jobs[i].sums, scratch_[worker]);
      });
    } catch (...) {
      for (const auto& [table, block] : marks) table->computed[block] = 0;
      throw;
    }
    for (const auto& [table, block] : marks) table->computed[block] = 1;
    misses_ += static_cast<long>(jobs.size());
  }
  return MappingFitness::fitness_batch(mappings);  // every block cached now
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
