#pragma once
// Training many small networks of one architecture at once. Each job is one network: it
// learns target variable `target` of its sample pool from all of the pool's input variables,
// with its own learning rate, epoch count and initialisation seed. Jobs on the same pool see
// the same minibatches (drawn from the pool's own seed), so a job trained alone and a job
// trained in a batch of hundreds follow the same path, step for step.
//
// One epoch of a pool of N tuples is floor(N / B) minibatches of B = min(batch_size, smallest
// pool) tuples of a fresh seeded permutation (the remainder waits for a later epoch, as with
// drop_last). Losses are the per-network mean squared errors, summed over networks, and Adam
// steps each network only while it still has epochs to go: the training kernel
// (train_kernel.h) network by network, or, with FitEngine::Torch, LibTorch's autograd and
// BatchedAdam over the whole stack.

#include <cstdint>
#include <functional>
#include <vector>

#include <torch/types.h>

#include "models/stacked_mlp.h"

namespace game {

struct SamplePool {
  torch::Tensor inputs;   // [N, m] float32, scaled
  torch::Tensor targets;  // [N, m] float32, scaled
  std::uint64_t order_seed = 0;
  std::int64_t size() const { return inputs.size(0); }
};

struct FitJob {
  int pool = 0;
  int target = 0;
  double learning_rate = 0.001;
  int epochs = 1;
  std::uint64_t init_seed = 0;
};

// Kernel: the hand-written training step (models/train_kernel.h), the default. Torch: the same
// steps as LibTorch ops with autograd and BatchedAdam, the reference the kernel is checked
// and benchmarked against (the results agree up to float rounding).
enum class FitEngine { Kernel, Torch };

struct FitOptions {
  int batch_size = 200;
  // Epoch counts after which each job is scored on its validation pool (same index as its
  // training pool); counts beyond a job's own epochs are skipped (NaN).
  std::vector<int> checkpoints;
  FitEngine engine = FitEngine::Kernel;
};

struct FitResult {
  StackedMlp networks;                              // one row per job, in job order
  std::vector<std::vector<double>> checkpoint_mse;  // [job][checkpoint]
  long steps = 0;                                   // minibatch steps taken (the longest job's)
};

using FitProgress = std::function<void(long step, long steps)>;

FitResult fit_batched(const Architecture& architecture, const std::vector<SamplePool>& train, const std::vector<SamplePool>& validation,
                      const std::vector<FitJob>& jobs, const FitOptions& options, const FitProgress& progress = {});

// The same jobs trained one network at a time (the baseline batching is measured against;
// the result has the same layout and, up to float rounding, the same values).
FitResult fit_separately(const Architecture& architecture, const std::vector<SamplePool>& train, const std::vector<SamplePool>& validation,
                         const std::vector<FitJob>& jobs, const FitOptions& options, const FitProgress& progress = {});

// Minibatch steps fit_batched will take for these jobs.
long fit_steps(const std::vector<SamplePool>& train, const std::vector<FitJob>& jobs, int batch_size);

// Mean squared error of network k on pools[pool_of[k]] against target column target_of[k].
std::vector<double> networks_mse(const StackedMlp& networks, const std::vector<SamplePool>& pools, const std::vector<int>& pool_of,
                                 const std::vector<int>& target_of);

}  // namespace game
