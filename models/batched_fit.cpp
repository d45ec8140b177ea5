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

namespace {

// Where every job's tuples are: the pools the jobs use, concatenated in pool order, each with
// its offset and its minibatch order, and per job its pool's slot, target, steps and rate.
struct FitLayout {
  std::int64_t batch = 0;
  torch::Tensor all_inputs, all_targets;
  std::vector<std::int64_t> offsets;
  std::vector<PoolOrder> orders;
  std::vector<std::int64_t> slot, target;
  std::vector<long> total_steps;
  std::vector<float> learning_rates;
  long steps = 0;
  // Jobs laid out pool by pool in equal numbers (as the trainer's cross-validation makes them)
  // take the pooled forward pass: one GEMM per pool for the first layer.
  bool pooled = false;
  std::vector<std::int64_t> rows;  // the current minibatch's rows, pool by pool

  std::int64_t pools_used() const { return static_cast<std::int64_t>(orders.size()); }
  void draw_rows(long step) {
    for (std::size_t s = 0; s < orders.size(); ++s) orders[s].rows(step, offsets[s], rows.data() + static_cast<std::int64_t>(s) * batch);
  }
};

void check_jobs(const std::vector<SamplePool>& train, const std::vector<FitJob>& jobs, int inputs) {
  if (jobs.empty()) throw InputError("fit: no networks to train");
  for (const auto& job : jobs) {
    if (job.pool < 0 || job.pool >= static_cast<int>(train.size())) throw InputError(fmt::format("fit: job pool {} does not exist", job.pool));
    if (job.target < 0 || job.target >= inputs) throw InputError(fmt::format("fit: job target {} is not a variable", job.target));
    if (job.epochs < 1) throw InputError(fmt::format("fit: epochs must be >= 1, got {}", job.epochs));
  }
}

FitLayout lay_out(const std::vector<SamplePool>& train, const std::vector<FitJob>& jobs, int batch_size) {
  FitLayout layout;
  layout.batch = batch_for(train, jobs, batch_size);
  std::vector<int> used;
  for (const auto& job : jobs)
    if (std::find(used.begin(), used.end(), job.pool) == used.end()) used.push_back(job.pool);
  std::sort(used.begin(), used.end());
  std::vector<torch::Tensor> inputs, targets;
  std::map<int, std::int64_t> slot_of_pool;
  std::int64_t offset = 0;
  for (int p : used) {
    const SamplePool& pool = train[static_cast<std::size_t>(p)];
    slot_of_pool[p] = static_cast<std::int64_t>(layout.orders.size());
    inputs.push_back(pool.inputs);
    targets.push_back(pool.targets);
    layout.offsets.push_back(offset);
    layout.orders.emplace_back(pool, layout.batch);
    offset += pool.size();
  }
  layout.all_inputs = torch::cat(inputs);
  layout.all_targets = torch::cat(targets);
  for (const FitJob& job : jobs) {
    layout.slot.push_back(slot_of_pool[job.pool]);
    layout.target.push_back(job.target);
    layout.total_steps.push_back(job.epochs * layout.orders[static_cast<std::size_t>(layout.slot.back())].steps_per_epoch());
    layout.learning_rates.push_back(static_cast<float>(job.learning_rate));
  }
  layout.steps = *std::max_element(layout.total_steps.begin(), layout.total_steps.end());
  const auto k_count = static_cast<std::int64_t>(jobs.size());
  const std::int64_t per_pool = k_count / layout.pools_used();
  layout.pooled = per_pool * layout.pools_used() == k_count;
  for (std::size_t k = 0; k < jobs.size() && layout.pooled; ++k) layout.pooled = layout.slot[k] == static_cast<std::int64_t>(k) / per_pool;
  layout.rows.resize(static_cast<std::size_t>(layout.pools_used() * layout.batch));
  return layout;
}

// Scores the jobs that have just completed a checkpoint epoch on their validation pools.
void score_checkpoints(const FitLayout& layout, const std::vector<FitJob>& jobs, const std::vector<SamplePool>& validation,
                       const FitOptions& options, long step, FitResult& result) {
  if (options.checkpoints.empty() || validation.empty()) return;
  std::vector<std::int64_t> due;
  std::vector<std::size_t> which;
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    const auto per_epoch = layout.orders[static_cast<std::size_t>(layout.slot[k])].steps_per_epoch();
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
}

// The project's own kernel (train_kernel.h): every job's network steps on its pool's minibatch,
// laid out column by column (inputs and targets) and padded with zeros.
void train_with_kernel(const Architecture& architecture, FitLayout& layout, const std::vector<FitJob>& jobs,
                       const std::vector<SamplePool>& validation, const FitOptions& options, const FitProgress& progress, FitResult& result) {
  const int m = architecture.inputs;
  const std::int64_t batch = layout.batch;
  std::vector<int> widths{m};
  for (int h : architecture.hidden) widths.push_back(h);
  widths.push_back(1);
  const TrainShape shape = train_shape(architecture.activation, widths);
  const auto parameters = static_cast<std::int64_t>(shape.parameters);
  const std::int64_t stride = train_padded(batch);
  const torch::Tensor inputs_rows = layout.all_inputs.to(torch::kFloat32).contiguous(), targets_rows = layout.all_targets.to(torch::kFloat32).contiguous();
  const float* input_values = inputs_rows.data_ptr<float>();
  const float* target_values = targets_rows.data_ptr<float>();
  std::vector<float> columns(static_cast<std::size_t>(layout.pools_used() * m * stride), 0.0f), labels(columns.size(), 0.0f);
  float* weights = result.networks.flat().data_ptr<float>();
  std::vector<float> first(jobs.size() * static_cast<std::size_t>(parameters), 0.0f), second(first.size(), 0.0f);
  TrainScratch scratch;
  for (long step = 0; step < layout.steps; ++step) {
    layout.draw_rows(step);
    for (std::int64_t s = 0; s < layout.pools_used(); ++s)
      for (std::int64_t b = 0; b < batch; ++b) {
        const std::int64_t row = layout.rows[static_cast<std::size_t>(s * batch + b)];
        for (int i = 0; i < m; ++i) {
          const auto at = static_cast<std::size_t>((s * m + i) * stride + b);
          columns[at] = input_values[row * m + i];
          labels[at] = target_values[row * m + i];
        }
      }
    // Every job trains from step 0 until its own last step, so its Adam step count is step + 1.
    const AdamStep adam = adam_step(1.0, step + 1);
    for (std::size_t k = 0; k < jobs.size(); ++k) {
      if (step >= layout.total_steps[k]) continue;
      const auto row_start = static_cast<std::size_t>(static_cast<std::int64_t>(k) * parameters);
      train_step(shape, weights + row_start, first.data() + row_start, second.data() + row_start,
                 adam.at_rate(static_cast<double>(layout.learning_rates[k])), columns.data() + layout.slot[k] * m * stride,
                 labels.data() + (layout.slot[k] * m + layout.target[k]) * stride, batch, stride, scratch);
    }
    score_checkpoints(layout, jobs, validation, options, step, result);
    if (progress) progress(step + 1, layout.steps);
  }
}

// LibTorch's autograd and the batched Adam (batched_adam.h), the reference the kernel is tested against.
void train_with_torch(const Architecture& architecture, FitLayout& layout, const std::vector<FitJob>& jobs,
                      const std::vector<SamplePool>& validation, const FitOptions& options, const FitProgress& progress, FitResult& result) {
  const int m = architecture.inputs;
  const auto k_count = static_cast<std::int64_t>(jobs.size());
  const std::int64_t batch = layout.batch;
  const torch::Tensor slot_index = torch::tensor(layout.slot, torch::kInt64);
  const torch::Tensor target_index = torch::tensor(layout.target, torch::kInt64).view({k_count, 1, 1}).expand({k_count, batch, 1});
  result.networks.flat().set_requires_grad(true);
  BatchedAdam adam(result.networks.flat(), torch::tensor(layout.learning_rates, torch::kFloat32));
  std::vector<std::uint8_t> active(jobs.size(), 1);
  for (long step = 0; step < layout.steps; ++step) {
    layout.draw_rows(step);
    const torch::Tensor row_tensor = torch::from_blob(layout.rows.data(), {layout.pools_used() * batch}, torch::kInt64);
    const torch::Tensor pool_inputs = layout.all_inputs.index_select(0, row_tensor).view({layout.pools_used(), batch, m});
    const torch::Tensor y = layout.all_targets.index_select(0, row_tensor)
                                .view({layout.pools_used(), batch, m})
                                .index_select(0, slot_index)
                                .gather(2, target_index)
                                .squeeze(2);
    const torch::Tensor predictions =
        layout.pooled ? result.networks.forward_pooled(pool_inputs) : result.networks.forward(pool_inputs.index_select(0, slot_index));
    const torch::Tensor loss = (predictions - y).pow(2).mean(1).sum();
    adam.zero_grad();
    loss.backward();
    for (std::size_t k = 0; k < jobs.size(); ++k) active[k] = step < layout.total_steps[k];
    adam.step(torch::from_blob(active.data(), {k_count}, torch::kUInt8).to(torch::kBool));
    score_checkpoints(layout, jobs, validation, options, step, result);
    if (progress) progress(step + 1, layout.steps);
  }
  result.networks.flat().set_requires_grad(false);
  result.networks.flat() = result.networks.flat().detach();
}

}  // namespace

FitResult fit_batched(const Architecture& architecture, const std::vector<SamplePool>& train, const std::vector<SamplePool>& validation,
                      const std::vector<FitJob>& jobs, const FitOptions& options, const FitProgress& progress) {
  check_jobs(train, jobs, architecture.inputs);
  FitLayout layout = lay_out(train, jobs, options.batch_size);
  FitResult result;
  result.networks = StackedMlp(architecture, static_cast<std::int64_t>(jobs.size()));
  for (std::size_t k = 0; k < jobs.size(); ++k) result.networks.initialize(static_cast<std::int64_t>(k), jobs[k].init_seed);
  result.checkpoint_mse.assign(jobs.size(), std::vector<double>(options.checkpoints.size(), std::numeric_limits<double>::quiet_NaN()));
  if (options.engine == FitEngine::Kernel)
    train_with_kernel(architecture, layout, jobs, validation, options, progress, result);
  else
    train_with_torch(architecture, layout, jobs, validation, options, progress, result);
  result.steps = layout.steps;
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
