#pragma once
// K small feed-forward networks of one architecture, stacked so they run as batched matmuls:
// layer l has weights [K, in_l, out_l] and biases [K, 1, out_l]; every network maps `inputs`
// values through the hidden layers (with the activation) to one linear output. All of a
// network's parameters live in one row of a flat [K, P] tensor and the layers are views into
// it, so an optimiser updates the whole stack with a handful of tensor ops.

#include <cstdint>
#include <string>
#include <vector>

#include <torch/types.h>

#include "models/activation.h"

namespace game {

inline constexpr std::size_t kMaxHiddenLayers = 16;

struct Architecture {
  int inputs = 1;
  std::vector<int> hidden;  // hidden layer widths, e.g. {20} or {10, 10}
  Activation activation = Activation::Tanh;

  std::string name() const;  // "tanh(10,10)"
  bool operator==(const Architecture& o) const { return inputs == o.inputs && hidden == o.hidden && activation == o.activation; }
  bool operator<(const Architecture& o) const;
};

class StackedMlp {
 public:
  StackedMlp() = default;
  // `count` networks, every parameter zero until initialize().
  StackedMlp(Architecture architecture, std::int64_t count);
  // From tensors of the stacked shapes; throws IoError naming `origin` if a shape is wrong.
  StackedMlp(Architecture architecture, std::vector<torch::Tensor> weights, std::vector<torch::Tensor> biases, const std::string& origin);

  // Glorot-uniform initialisation of network `row` from its own seed, as scikit-learn does it
  // (weights and biases uniform in +-sqrt(6 / (fan_in + fan_out)), 2 instead of 6 for
  // logistic). A network's initial weights depend only on its seed, never on its neighbours.
  void initialize(std::int64_t row, std::uint64_t seed);

  const Architecture& architecture() const { return architecture_; }
  std::int64_t count() const { return count_; }
  int layers() const { return static_cast<int>(widths_.size()) - 1; }
  // Views into the flat parameters: [K, in_l, out_l] and [K, 1, out_l].
  torch::Tensor weight(int layer) const;
  torch::Tensor bias(int layer) const;
  // [K, P]: every parameter of network k in row k.
  const torch::Tensor& flat() const { return flat_; }
  torch::Tensor& flat() { return flat_; }

  // x: [K, B, inputs] (each network its own batch) -> [K, B].
  torch::Tensor forward(const torch::Tensor& x) const;
  // x: [B, inputs] shared by every network -> [K, B].
  torch::Tensor forward_shared(const torch::Tensor& x) const;
  // x: [P, B, inputs], one batch per pool, where networks p * K/P .. (p + 1) * K/P - 1 all
  // read pool p's batch -> [K, B]. One GEMM per pool feeds all of its networks' hidden units
  // instead of one small GEMM per network; the same values as forward() up to rounding.
  torch::Tensor forward_pooled(const torch::Tensor& x) const;

  // A copy holding only the networks at `rows` (int64 indices).
  StackedMlp select(const torch::Tensor& rows) const;

 private:
  Architecture architecture_;
  std::int64_t count_ = 0;
  std::vector<std::int64_t> widths_;          // inputs, hidden..., 1
  std::vector<std::int64_t> weight_offsets_;  // column of layer l's weights in flat_
  std::vector<std::int64_t> bias_offsets_;
  torch::Tensor flat_;
};

}  // namespace game
