#pragma once
// The offline fitness of an intertask mapping (the paper's eq.): D_source is mapped into the
// target's columns and the target's transition networks say how well the mapped tuples fit
// the target dynamics. For state genes chi_S and action genes chi_A, a source tuple
// (s, a_s, s') counts for every target action a_t with chi_A[a_t] == a_s, with inputs
// x_k = s[chi_S[k]] and labels y_j = s'[chi_S[j]] (all scaled to [0, 1] by each task's bounds);
// for each (a_t, j), MSE of network T(a_t, j) over those tuples; fitness = mean over the v x m
// pairs of 1 - MSE. A pair with no tuples counts as MSE = 1 (and is reported with n = 0).
//
// Separability and the cache: the networks' inputs depend only on chi_S, so the sum of squared
// errors of network T(a, j) over the source tuples of action b, under chi_S, is one number
// that every mapping with those state genes and a -> b shares. Those (a, b) blocks are
// computed when first asked for (m networks over one source action's tuples) and cached by
// the state genes' id: an FE costs at most v blocks, often none, and MASTER's u x v scores per
// state mapping cost one pass of each network over the source data.
//
// A block runs on network_kernel.h (folded first layers, vectorised activations, no torch);
// block_errors_torch is the LibTorch formulation it replaced, kept as the reference the tests
// and the bench compare against. fitness_batch spreads a generation's missing blocks over
// set_threads() threads (default 1); every block is computed by the same code whichever thread
// runs it, so the results are bit for bit those of one thread.

#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include <torch/types.h>

#include "data/transition_dataset.h"
#include "fitness/network_kernel.h"
#include "models/transition_bank.h"
#include "search/mapping_fitness.h"

namespace game {

// Squared-error sums for one set of state genes, filled block by block.
struct ErrorTable {
  int v = 0, u = 0, m = 0;
  std::vector<double> sse;     // [v][u][m]: sum over source tuples of action b of (T(a, j) - y_j)^2
  std::vector<char> computed;  // [v][u]
  double sum(int a, int b, int j) const { return sse[(static_cast<std::size_t>(a) * u + b) * m + j]; }
};

struct PairError {
  int target_action = 0;
  int target_variable = 0;
  double mse = 1.0;
  long n = 0;
};

class MappedFitness final : public MappingFitness {
 public:
  // Throws InputError when the two tasks cannot be paired (no tuples at all, say).
  MappedFitness(const TransitionBank& target_models, const TransitionDataset& source_data);

  MappingSpace space() const override { return space_; }
  double action_score(const std::vector<int>& state, int target_action, int source_action) override;
  // m networks x source_action's tuples.
  long action_cost(int /*target_action*/, int source_action) const override { return space_.target_variables * source_tuples(source_action); }

  // Per (target action, target variable): MSE and tuple count.
  std::vector<PairError> pairs(const IntertaskMapping& mapping);
  // Uncached, for benchmarks: the fitness from the v blocks the mapping needs.
  double fitness_uncached(const IntertaskMapping& mapping) const;
  // The sums of squared errors of T(a, j), j = 0..m-1, over source action b's tuples.
  // Thread-safe (each thread has its own scratch).
  std::vector<double> block_errors(const std::vector<int>& state, int target_action, int source_action) const;
  // The same with LibTorch's ops (index_select, the bank's predict_action, a double sum): the
  // reference the kernel agrees with to float rounding.
  std::vector<double> block_errors_torch(const std::vector<int>& state, int target_action, int source_action) const;

  // The population in order, its missing blocks computed on threads() threads: the same
  // values, cache contents and blocks_computed() as fitness() one mapping at a time.
  std::vector<double> fitness_batch(const std::vector<IntertaskMapping>& mappings) override;
  void set_threads(int threads) { threads_ = threads < 1 ? 1 : threads; }
  int threads() const { return threads_; }

  std::size_t cache_size() const { return cache_.size(); }
  // Blocks computed (cache misses).
  long blocks_computed() const { return misses_; }
  long source_tuples(int source_action) const {
    return block_start_[static_cast<std::size_t>(source_action) + 1] - block_start_[static_cast<std::size_t>(source_action)];
  }
  const TaskSpec& source_task() const { return source_task_; }
  const TaskSpec& target_task() const { return bank_.task(); }

 private:
  const TransitionBank& bank_;
  TaskSpec source_task_;
  MappingSpace space_;
  torch::Tensor states_;                   // [N, n] scaled source states, sorted by action
  torch::Tensor next_states_;              // [N, n] scaled
  std::vector<std::int64_t> block_start_;  // rows of source action b: [start[b], start[b + 1])
  // The kernel's layout: per source action, its tuples column by column, padded (network_kernel.h).
  std::vector<std::vector<float>> columns_, next_columns_;
  std::vector<KernelNetwork> networks_;  // [a * m + j]
  int threads_ = 1;
  std::vector<KernelScratch> scratch_;  // fitness_batch's workers'
  void check_state(const std::vector<int>& state) const;
  void block_errors_into(const std::vector<int>& state, int target_action, int source_action, double* sums, KernelScratch& scratch) const;
  ErrorTable& table_for(const std::vector<int>& state);
  const ErrorTable& table_with(const std::vector<int>& state, int target_action, int source_action);
  std::unordered_map<std::string, ErrorTable> cache_;
  long misses_ = 0;
};

}  // namespace game
