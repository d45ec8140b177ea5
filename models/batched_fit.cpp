#include "models/batched_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <torch/torch.h>

#include <fmt/format.h>

#include "models/batched_adam.h"
#include "models/train_kernel.h"
#include "util/errors.h"
#include "util/random.h"
#include "util/seed_streams.h"

namespace game {

namespace {

std::int64_t batch_for(const std::vector<SamplePool>& train, const std::vector<FitJob>& jobs, int batch_size) {
  std::int64_t smallest = std::numeric_limits<std::int64_t>::max();
  for (const auto& job : jobs) smallest = std::min(smallest, train[static_cast<std::size_t>(job.pool)].size());
  return std::max<std::int64_t>(1, std::min<std::int64_t>(batch_size, smallest));
}

// The seeded permutation of one pool, redrawn at each of its epochs.
class PoolOrder {
 public:
  PoolOrder(const SamplePool& pool, std::int64_t batch)
      : pool_(pool), batch_(batch), steps_per_epoch_(std::max<std::int64_t>(1, pool.size() / batch)) {}
  std::int64_t steps_per_epoch() const { return steps_per_epoch_; }
  // Writes the pool rows of minibatch `step` into out[0..batch).
  void rows(long step, std::int64_t offset, std::int64_t* out) {
    const long epoch = step / steps_per_epoch_;
    if (epoch != epoch_) {
      epoch_ = epoch;
      order_.resize(static_cast<std::size_t>(pool_.size()));
      for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = static_cast<std::int64_t>(i);
      Rng rng(derive_seed(pool_.order_seed, seed_streams::kEpochOrder, static_cast<std::uint64_t>(epoch)));
      for (std::size_t i = order_.size(); i > 1; --i) std::swap(order_[i - 1], order_[rng.below(i)]);
    }
    const std::size_t first = static_cast<std::size_t>((step % steps_per_epoch_) * batch_);
    for (std::int64_t b = 0; b < batch_; ++b) out[b] = offset + order_[(first + static_cast<std::size_t>(b)) % order_.size()];
  }

 private:
  const SamplePool& pool_;
  std::int64_t batch_;
  std::int64_t steps_per_epoch_;
  long epoch_ = -1;
  std::vector<std::int64_t> order_;
};

}  // namespace

long fit_steps(const std::vector<SamplePool>& train, const std::vector<FitJob>& jobs, int batch_size) {
  if (jobs.empty()) return 0;
  const std::int64_t batch = batch_for(train, jobs, batch_size);
  long steps = 0;
  for (const auto& job : jobs)
    steps = std::max<long>(steps, job.epochs * std::max<std::int64_t>(1, train[static_cast<std::size_t>(job.pool)].size() / batch));
  return steps;
}

std::vector<double> networks_mse(const StackedMlp& networks, const std::vector<SamplePool>& pools, const std::vector<int>& pool_of,
                                 const std::vector<int>& target_of) {
  torch::NoGradGuard no_grad;
  constexpr std::int64_t kChunk = 16384;
  std::vector<double> mse(pool_of.size(), std::numeric_limits<double>::quiet_NaN());
  std::map<int, std::vector<std::int64_t>> rows_by_pool;
  for (std::size_t k = 0; k < pool_of.size(); ++k) rows_by_pool[pool_of[k]].push_back(static_cast<std::int64_t>(k));
  for (auto& [pool_index, rows] : rows_by_pool) {
    const SamplePool& pool = pools[static_cast<std::size_t>(pool_index)];
    const torch::Tensor row_tensor = torch::tensor(rows, torch::kInt64);
    const StackedMlp subset = networks.select(row_tensor);
    std::vector<std::int64_t> targets;
    for (auto k : rows) targets.push_back(target_of[static_cast<std::size_t>(k)]);
    const torch::Tensor target_columns = torch::tensor(targets, torch::kInt64);
    torch::Tensor sum = torch::zeros({static_cast<std::int64_t>(rows.size())}, torch::kFloat64);
    for (std::int64_t start = 0; start < pool.size(); start += kChunk) {
      const std::int64_t count = std::min(kChunk, pool.size() - start);
      const torch::Tensor predictions = subset.forward_shared(pool.inputs.narrow(0, start, count));  // [K, C]
      const torch::Tensor truth = pool.targets.narrow(0, start, count).index_select(1, target_columns).t();
      sum += (predictions - truth).to(torch::kFloat64).pow(2).sum(1);
    }
    for (std::size_t i = 0; i < rows.size(); ++i)
      mse[static_cast<std::size_t>(rows[i])] = sum[static_cast<std::int64_t>(i)].item<double>() / static_cast<double>(pool.size());
  }
  return mse;
}

FitResult fit_batched(const Architecture& architecture, const std::vector<SamplePool>& train, const std::vector<SamplePool>& validation,
                      const std::vector<FitJob>& jobs, const FitOptions& options, const FitProgress& progress) {
  if (jobs.empty()) throw InputError("fit: no networks to train");
  const auto k_count = static_cast<std::int64_t>(jobs.size());
  const std::int64_t batch = batch_for(train, jobs, options.batch_size);
  const int m = architecture.inputs;

  // Which pools are used, and where their tuples sit in one concatenated tensor.
  std::vector<int> used;
  for (const auto& job : jobs) {
    if (job.pool < 0 || job.pool >= static_cast<int>(train.size())) throw InputError(fmt::format("fit: job pool {} does not exist", job.pool));
    if (job.target < 0 || job.target >= m) throw InputError(fmt::format("fit: job target {} is not a variable", job.target));
    if (job.epochs < 1) throw InputError(fmt::format("fit: epochs must be >= 1, got {}", job.epochs));
    if (std::find(used.begin(), used.end(), job.pool) == used.end()) used.push_back(job.pool);
  }
  std::sort(used.begin(), used.end());
  std::vector<torch::Tensor> inputs, targets;
  std::vector<std::int64_t> offsets;
  std::vector<PoolOrder> orders;
  std::map<int, std::int64_t> slot_of_pool;
  std::int64_t offset = 0;
  for (int p : used) {
    const SamplePool& pool = train[static_cast<std::size_t>(p)];
    slot_of_pool[p] = static_cast<std::int64_t>(orders.size());
    inputs.push_back(pool.inputs);
    targets.push_back(pool.targets);
    offsets.push_back(offset);
    orders.emplace_back(pool, batch);
    offset += pool.size();
  }
  const torch::Tensor all_inputs = torch::cat(inputs), all_targets = torch::cat(targets);
  const auto pools_used = static_cast<std::int64_t>(used.size());

  std::vector<std::int64_t> slot(jobs.size()), target(jobs.size());
  std::vector<long> total_steps(jobs.size());
  std::vector<float> learning_rates(jobs.size());
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    slot[k] = slot_of_pool[jobs[k].pool];
    target[k] = jobs[k].target;
    total_steps[k] = jobs[k].epochs * orders[static_cast<std::size_t>(slot[k])].steps_per_epoch();
    learning_rates[k] = static_cast<float>(jobs[k].learning_rate);
  }
  const long steps = *std::max_element(total_steps.begin(), total_steps.end());
  // Jobs laid out pool by pool in equal numbers (as the trainer's cross-validation makes them)
  // take the pooled forward pass: one GEMM per pool for the first layer.
  const std::int64_t per_pool = k_count / pools_used;
  bool pooled = per_pool * pools_used == k_count;
  for (std::size_t k = 0; k < jobs.size() && pooled; ++k) pooled = slot[k] == static_cast<std::int64_t>(k) / per_pool;
  const torch::Tensor slot_index = torch::tensor(slot, torch::kInt64);
  const torch::Tensor target_index = torch::tensor(target, torch::kInt64).view({k_count, 1, 1}).expand({k_count, batch, 1});

  FitResult result;
  result.networks = StackedMlp(architecture, k_count);
  for (std::size_t k = 0; k < jobs.size(); ++k) result.networks.initialize(static_cast<std::int64_t>(k), jobs[k].init_seed);
  result.checkpoint_mse.assign(jobs.size(), std::vector<double>(options.checkpoints.size(), std::numeric_limits<double>::quiet_NaN()));

  // Scores the jobs that have just completed a checkpoint epoch on their validation pools.
  auto score_checkpoints = [&](long step) {
    if (options.checkpoints.empty() || validation.empty()) return;
    std::vector<std::int64_t> due;
    std::vector<std::size_t> which;
    for (std::size_t k = 0; k < jobs.size(); ++k) {
      const auto per_epoch = orders[static_cast<std::size_t>(slot[k])].steps_per_epoch();
      if ((step + 1) % per_epoch != 0) continue;
      const long epoch = (step + 1) / per_epoch;
      for (std::size_t c = 0; c < options.checkpoints.size(); ++c)
        if (options.checkpoints[c] == epoch && epoch <= jobs[k].epochs) {
          due.push_back(static_cast<std::int64_t>(k));
          which.push_back(c);
        }
    }
    if (due.empty()) return;
    const StackedMlp scored = result.networks.select(torch::tensor(due, torch::kInt64));
    std::vector<int> pool_of, target_of;
    for (auto k : due) {
      pool_of.push_back(jobs[static_cast<std::size_t>(k)].pool);
      target_of.push_back(jobs[static_cast<std::size_t>(k)].target);
    }
    const auto mse = networks_mse(scored, validation, pool_of, target_of);
    for (std::size_t i = 0; i < due.size(); ++i) result.checkpoint_mse[static_cast<std::size_t>(due[i])][which[i]] = mse[i];
  };
  std::vector<std::int64_t> rows(static_cast<std::size_t>(pools_used * batch));
  auto draw_rows = [&](long step) {
    for (std::int64_t s = 0; s < pools_used; ++s)
      orders[static_cast<std::size_t>(s)].rows(step, offsets[static_cast<std::size_t>(s)], rows.data() + s * batch);
  };

  if (options.engine == FitEngine::Kernel) {
    // The minibatch of every pool column by column (inputs and targets), padded with zeros.
    std::vector<int> widths{m};
    for (int h : architecture.hidden) widths.push_back(h);
    widths.push_back(1);
    const TrainShape shape = train_shape(architecture.activation, widths);
    const auto parameters = static_cast<std::int64_t>(shape.parameters);
    const std::int64_t stride = train_padded(batch);
    const torch::Tensor inputs_rows = all_inputs.to(torch::kFloat32).contiguous(), targets_rows = all_targets.to(torch::kFloat32).contiguous();
    const float* input_values = inputs_rows.data_ptr<float>();
    const float* target_values = targets_rows.data_ptr<float>();
    std::vector<float> columns(static_cast<std::size_t>(pools_used * m * stride), 0.0f), labels(columns.size(), 0.0f);
    float* weights = result.networks.flat().data_ptr<float>();
    std::vector<float> first(static_cast<std::size_t>(k_count * parameters), 0.0f), second(first.size(), 0.0f);
    TrainScratch scratch;
    for (long step = 0; step < steps; ++step) {
      draw_rows(step);
      for (std::int64_t s = 0; s < pools_used; ++s)
        for (std::int64_t b = 0; b < batch; ++b) {
          const std::int64_t row = rows[static_cast<std::size_t>(s * batch + b)];
          for (int i = 0; i < m; ++i) {
            const auto at = static_cast<std::size_t>((s * m + i) * stride + b);
            columns[at] = input_values[row * m + i];
            labels[at] = target_values[row * m + i];
          }
        }
      // Every job trains from step 0 until its own last step, so its Adam step count is step + 1.
      const AdamStep adam = adam_step(1.0, step + 1);
      for (std::size_t k = 0; k < jobs.size(); ++k) {
        if (step >= total_steps[k]) continue;
        const auto row_start = static_cast<std::size_t>(static_cast<std::int64_t>(k) * parameters);
        train_step(shape, weights + row_start, first.data() + row_start, second.data() + row_start,
                   adam.at_rate(static_cast<double>(learning_rates[k])), columns.data() + slot[k] * m * stride,
                   labels.data() + (slot[k] * m + target[k]) * stride, batch, stride, scratch);
      }
      score_checkpoints(step);
      if (progress) progress(step + 1, steps);
    }
    result.steps = steps;
    return result;
  }

  result.networks.flat().set_requires_grad(true);
  BatchedAdam adam(result.networks.flat(), torch::tensor(learning_rates, torch::kFloat32));
  std::vector<std::uint8_t> active(jobs.size(), 1);
  for (long step = 0; step < steps; ++step) {
    draw_rows(step);
    const torch::Tensor row_tensor = torch::from_blob(rows.data(), {pools_used * batch}, torch::kInt64);
    const torch::Tensor pool_inputs = all_inputs.index_select(0, row_tensor).view({pools_used, batch, m});
    const torch::Tensor y =
        all_targets.index_select(0, row_tensor).view({pools_used, batch, m}).index_select(0, slot_index).gather(2, target_index).squeeze(2);
    const torch::Tensor predictions =
        pooled ? result.networks.forward_pooled(pool_inputs) : result.networks.forward(pool_inputs.index_select(0, slot_index));
    const torch::Tensor loss = (predictions - y).pow(2).mean(1).sum();
    adam.zero_grad();
    loss.backward();
    for (std::size_t k = 0; k < jobs.size(); ++k) active[k] = step < total_steps[k];
    adam.step(torch::from_blob(active.data(), {k_count}, torch::kUInt8).to(torch::kBool));
    score_checkpoints(step);
    if (progress) progress(step + 1, steps);
  }
  result.networks.flat().set_requires_grad(false);
  result.networks.flat() = result.networks.flat().detach();
  result.steps = steps;
  return result;
}

FitResult fit_separately(const Architecture& architecture, const std::vector<SamplePool>& train, const std::vector<SamplePool>& validation,
                         const std::vector<FitJob>& jobs, const FitOptions& options, const FitProgress& progress) {
  FitResult result;
  std::vector<torch::Tensor> rows;
  long total = 0;
  for (const auto& job : jobs) total += fit_steps(train, {job}, options.batch_size);
  long done = 0;
  for (const auto& job : jobs) {
    FitResult one = fit_batched(architecture, train, validation, {job}, options, [&](long step, long) {
      if (progress) progress(done + step, total);
    });
    done += one.steps;
    result.steps += one.steps;
    rows.push_back(one.networks.flat());
    result.checkpoint_mse.push_back(one.checkpoint_mse[0]);
  }
  result.networks = StackedMlp(architecture, static_cast<std::int64_t>(jobs.size()));
  result.networks.flat() = torch::cat(rows);
  return result;
}

}  // namespace game
