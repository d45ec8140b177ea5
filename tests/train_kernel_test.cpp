// The hand-written training step against LibTorch: its gradient equals autograd's on the same
// network and minibatch, and its step is torch's Adam, on every instruction set this CPU runs
// (whole fits by the two engines: batched_fit_test.cpp).

#include <gtest/gtest.h>

#include <torch/torch.h>

#include "models/simd_target.h"
#include "models/stacked_mlp.h"
#include "models/train_kernel.h"

namespace game {
namespace {

struct Case {
  Activation activation;
  std::vector<int> hidden;
};

// The minibatch column by column, with nonzero junk past the batch that must not count.
std::vector<float> columns_of(const torch::Tensor& rows, std::int64_t stride, float junk) {
  const std::int64_t n = rows.size(0), width = rows.dim() == 1 ? 1 : rows.size(1);
  std::vector<float> out(static_cast<std::size_t>(width * stride), junk);
  const torch::Tensor r = rows.reshape({n, width}).contiguous();
  for (std::int64_t i = 0; i < width; ++i)
    for (std::int64_t b = 0; b < n; ++b) out[static_cast<std::size_t>(i * stride + b)] = r[b][i].item<float>();
  return out;
}

class TrainKernelOnEveryTarget : public ::testing::Test {
 protected:
  void TearDown() override { set_kernel_target(best_); }
  const std::string best_ = kernel_target();
};

TEST_F(TrainKernelOnEveryTarget, GradientEqualsAutogradAndTheStepIsAdams) {
  const std::int64_t inputs = 3, batch = 37;  // not a multiple of any vector width: the tail is masked
  const std::int64_t stride = train_padded(batch);
  torch::manual_seed(3);
  const torch::Tensor x = torch::rand({batch, inputs}) * 2 - 1, y = torch::rand({batch});
  const std::vector<float> x_columns = columns_of(x, stride, 0.75f), labels = columns_of(y, stride, -3.0f);
  for (const std::string& target : kernel_targets()) {
    ASSERT_TRUE(set_kernel_target(target));
    for (const Case& c : {Case{Activation::Tanh, {5}}, Case{Activation::Logistic, {5}}, Case{Activation::Relu, {6}},
                          Case{Activation::Tanh, {4, 3}}, Case{Activation::Logistic, {4, 3}}, Case{Activation::Relu, {5, 4}}}) {
      const Architecture architecture{static_cast<int>(inputs), c.hidden, c.activation};
      const std::string name = target + " " + architecture.name();
      StackedMlp reference(architecture, 1);
      reference.initialize(0, 17);
      // Autograd's gradient of the mean squared error, then torch's own Adam (one step).
      torch::Tensor p = reference.flat().clone().requires_grad_(true);
      StackedMlp view(architecture, 1);
      view.flat() = p;
      const torch::Tensor loss = (view.forward(x.unsqueeze(0)).squeeze(0) - y).pow(2).mean();
      loss.backward();
      const torch::Tensor autograd = p.grad().clone();
      torch::optim::Adam adam({p}, torch::optim::AdamOptions(0.05));
      adam.step();

      std::vector<float> ours(reference.flat().data_ptr<float>(), reference.flat().data_ptr<float>() + reference.flat().numel());
      std::vector<float> first(ours.size(), 0.0f), second(ours.size(), 0.0f), gradient(ours.size(), 0.0f);
      std::vector<int> widths{static_cast<int>(inputs)};
      widths.insert(widths.end(), c.hidden.begin(), c.hidden.end());
      widths.push_back(1);
      const TrainShape shape = train_shape(c.activation, widths);
      ASSERT_EQ(shape.parameters, ours.size()) << name;
      TrainScratch scratch;
      train_step(shape, ours.data(), first.data(), second.data(), adam_step(0.05, 1), x_columns.data(), labels.data(), batch, stride, scratch,
                 gradient.data());
      const torch::Tensor kernel_gradient = torch::from_blob(gradient.data(), {1, static_cast<std::int64_t>(gradient.size())}).clone();
      EXPECT_TRUE(torch::allclose(kernel_gradient, autograd, 1e-4, 1e-6)) << name << "\nkernel " << kernel_gradient << "\nautograd " << autograd;
      EXPECT_GT(autograd.abs().max().item<float>(), 1e-3) << name;  // a gradient worth comparing
      const torch::Tensor kernel_step = torch::from_blob(ours.data(), {1, static_cast<std::int64_t>(ours.size())}).clone();
      EXPECT_TRUE(torch::allclose(kernel_step, p.detach(), 1e-5, 1e-6)) << name;
    }
  }
}

}  // namespace
}  // namespace game
