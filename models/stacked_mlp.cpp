#include "models/stacked_mlp.h"

#include <cmath>
#include <tuple>

#include <torch/torch.h>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "util/errors.h"
#include "util/random.h"

namespace game {

std::string Architecture::name() const { return fmt::format("{}({})", activation_name(activation), fmt::join(hidden, ",")); }

bool Architecture::operator<(const Architecture& o) const {
  return std::tie(inputs, hidden, activation) < std::tie(o.inputs, o.hidden, o.activation);
}

StackedMlp::StackedMlp(Architecture architecture, std::int64_t count) : architecture_(std::move(architecture)), count_(count) {
  if (architecture_.inputs < 1) throw InputError(fmt::format("network inputs must be >= 1, got {}", architecture_.inputs));
  // The training and fitness kernels compute at least one hidden layer.
  if (architecture_.hidden.empty()) throw InputError("a network needs at least one hidden layer, got hidden []");
  if (architecture_.hidden.size() > kMaxHiddenLayers)
    throw InputError(fmt::format("a network has at most {} hidden layers, got {}", kMaxHiddenLayers, architecture_.hidden.size()));
  for (int h : architecture_.hidden)
    if (h < 1 || h > 4096) throw InputError(fmt::format("hidden layer width must be in 1..4096, got {}", h));
  widths_.push_back(architecture_.inputs);
  for (int h : architecture_.hidden) widths_.push_back(h);
  widths_.push_back(1);
  std::int64_t columns = 0;
  for (int l = 0; l < layers(); ++l) {
    weight_offsets_.push_back(columns);
    columns += widths_[static_cast<std::size_t>(l)] * widths_[static_cast<std::size_t>(l) + 1];
    bias_offsets_.push_back(columns);
    columns += widths_[static_cast<std::size_t>(l) + 1];
  }
  flat_ = torch::zeros({count, columns});
}

StackedMlp::StackedMlp(Architecture architecture, std::vector<torch::Tensor> weights, std::vector<torch::Tensor> biases, const std::string& origin)
    : StackedMlp(std::move(architecture), weights.empty() ? 0 : weights[0].size(0)) {
  if (static_cast<int>(weights.size()) != layers() || biases.size() != weights.size())
    throw IoError(fmt::format("{}: {} has {} layers, expected {}", origin, architecture_.name(), weights.size(), layers()));
  torch::NoGradGuard no_grad;
  for (int l = 0; l < layers(); ++l) {
    const auto& w = weights[static_cast<std::size_t>(l)];
    const auto& b = biases[static_cast<std::size_t>(l)];
    if (w.sizes() != weight(l).sizes() || b.sizes() != bias(l).sizes() || w.scalar_type() != torch::kFloat32 || b.scalar_type() != torch::kFloat32)
      throw IoError(fmt::format("{}: layer {} of {} has shapes [{}] and [{}], expected float32 [{}] and [{}]", origin, l, architecture_.name(),
                                fmt::join(w.sizes().vec(), ","), fmt::join(b.sizes().vec(), ","), fmt::join(weight(l).sizes().vec(), ","),
                                fmt::join(bias(l).sizes().vec(), ",")));
    weight(l).copy_(w);
    bias(l).copy_(b);
  }
}

torch::Tensor StackedMlp::weight(int layer) const {
  const auto in = widths_[static_cast<std::size_t>(layer)], out = widths_[static_cast<std::size_t>(layer) + 1];
  return flat_.narrow(1, weight_offsets_[static_cast<std::size_t>(layer)], in * out).view({count_, in, out});
}

torch::Tensor StackedMlp::bias(int layer) const {
  const auto out = widths_[static_cast<std::size_t>(layer) + 1];
  return flat_.narrow(1, bias_offsets_[static_cast<std::size_t>(layer)], out).view({count_, 1, out});
}

void StackedMlp::initialize(std::int64_t row, std::uint64_t seed) {
  torch::NoGradGuard no_grad;
  Rng rng(seed);
  const double factor = architecture_.activation == Activation::Logistic ? 2.0 : 6.0;
  std::vector<float> values(static_cast<std::size_t>(flat_.size(1)));
  for (int l = 0; l < layers(); ++l) {
    const auto fan_in = widths_[static_cast<std::size_t>(l)], fan_out = widths_[static_cast<std::size_t>(l) + 1];
    const double bound = std::sqrt(factor / static_cast<double>(fan_in + fan_out));
    const auto w0 = static_cast<std::size_t>(weight_offsets_[static_cast<std::size_t>(l)]);
    const auto b0 = static_cast<std::size_t>(bias_offsets_[static_cast<std::size_t>(l)]);
    for (std::size_t i = 0; i < static_cast<std::size_t>(fan_in * fan_out); ++i) values[w0 + i] = static_cast<float>(rng.uniform(-bound, bound));
    for (std::size_t i = 0; i < static_cast<std::size_t>(fan_out); ++i) values[b0 + i] = static_cast<float>(rng.uniform(-bound, bound));
  }
  flat_[row].copy_(torch::from_blob(values.data(), {flat_.size(1)}, torch::kFloat32));
}

namespace {

// The one-output last layer as a multiply and a sum over the hidden units ([K, B, h] -> [K, B]):
// elementwise work instead of K matrix-vector GEMM calls.
torch::Tensor output_layer(const torch::Tensor& h, const torch::Tensor& weight, const torch::Tensor& bias) {
  return (h * weight.transpose(1, 2)).sum(2) + bias.squeeze(2);
}

}  // namespace

torch::Tensor StackedMlp::forward(const torch::Tensor& x) const {
  torch::Tensor h = x;
  for (int l = 0; l + 1 < layers(); ++l) h = apply_activation(architecture_.activation, torch::baddbmm(bias(l), h, weight(l)));
  return output_layer(h, weight(layers() - 1), bias(layers() - 1));
}

torch::Tensor StackedMlp::forward_pooled(const torch::Tensor& x) const {
  const std::int64_t pools = x.size(0), batch = x.size(1), per_pool = count_ / pools;
  if (layers() < 2 || per_pool * pools != count_) return forward(x.repeat_interleave(per_pool, 0));
  const auto in = widths_[0], out = widths_[1];
  // [P, B, in] x [P, in, K_p * h]: the pool's networks side by side in the columns.
  const torch::Tensor w = weight(0).view({pools, per_pool, in, out}).permute({0, 2, 1, 3}).reshape({pools, in, per_pool * out});
  torch::Tensor h = torch::bmm(x, w).view({pools, batch, per_pool, out}).permute({0, 2, 1, 3}).reshape({count_, batch, out});
  h = apply_activation(architecture_.activation, h + bias(0));
  for (int l = 1; l + 1 < layers(); ++l) h = apply_activation(architecture_.activation, torch::baddbmm(bias(l), h, weight(l)));
  return output_layer(h, weight(layers() - 1), bias(layers() - 1));
}

torch::Tensor StackedMlp::forward_shared(const torch::Tensor& x) const {
  // First layer as one GEMM into every network's hidden units: [B, in] x [in, K * out].
  const auto in = widths_[0], out = widths_[1], b = x.size(0);
  torch::Tensor h = torch::matmul(x, weight(0).permute({1, 0, 2}).reshape({in, count_ * out})).view({b, count_, out}).transpose(0, 1);
  h = h + bias(0);
  for (int l = 1; l < layers(); ++l) {
    if (torch::GradMode::is_enabled())
      h = apply_activation(architecture_.activation, h);
    else
      apply_activation_(architecture_.activation, h);
    h = torch::baddbmm(bias(l), h, weight(l));
  }
  return h.squeeze(2);
}

StackedMlp StackedMlp::select(const torch::Tensor& rows) const {
  torch::NoGradGuard no_grad;
  StackedMlp out(architecture_, rows.size(0));
  out.flat_ = flat_.index_select(0, rows).detach();
  return out;
}

}  // namespace game
