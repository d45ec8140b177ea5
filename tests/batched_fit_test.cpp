// The batched training engines: one batch of K networks computes what K separate runs would,
// and the training kernel fits the same networks as LibTorch.

#include <gtest/gtest.h>

#include <torch/torch.h>

#include "models/batched_adam.h"
#include "models/batched_fit.h"
#include "models/stacked_mlp.h"

namespace game {
namespace {

SamplePool random_pool(std::int64_t n, std::uint64_t seed) {
  torch::manual_seed(static_cast<std::uint64_t>(seed));
  torch::Tensor x = torch::rand({n, 3});
  torch::Tensor y = torch::stack({x.select(1, 0) * 0.5 + x.select(1, 1) * x.select(1, 2), torch::sin(3 * x.select(1, 1)), 1 - x.select(1, 2)}, 1);
  return {x, y, seed * 7 + 1};
}

class BatchedFitByEngine : public ::testing::TestWithParam<FitEngine> {};

TEST_P(BatchedFitByEngine, BatchEqualsSeparateRuns) {
  const std::vector<SamplePool> pools{random_pool(600, 1), random_pool(450, 2)};
  const std::vector<FitJob> jobs{{0, 0, 0.01, 3, 11}, {0, 1, 0.1, 2, 12}, {1, 2, 0.001, 4, 13}, {1, 0, 0.05, 1, 14}, {0, 2, 0.2, 3, 15}};
  const Architecture architecture{3, {6, 5}, Activation::Tanh};
  const FitOptions options{100, {1, 2}, GetParam()};
  const FitResult together = fit_batched(architecture, pools, pools, jobs, options);
  const FitResult separately = fit_separately(architecture, pools, pools, jobs, options);
  EXPECT_TRUE(torch::allclose(together.networks.flat(), separately.networks.flat(), 1e-5, 1e-6));
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    const FitResult alone = fit_batched(architecture, pools, pools, {jobs[k]}, options);
    EXPECT_TRUE(torch::allclose(together.networks.flat()[static_cast<std::int64_t>(k)], alone.networks.flat()[0], 1e-5, 1e-6)) << "job " << k;
    for (std::size_t c = 0; c < 2; ++c) {
      if (std::isnan(alone.checkpoint_mse[0][c])) {
        EXPECT_TRUE(std::isnan(together.checkpoint_mse[k][c]));
      } else {
        EXPECT_NEAR(together.checkpoint_mse[k][c], alone.checkpoint_mse[0][c], 1e-6);
      }
    }
  }
  EXPECT_TRUE(std::isnan(together.checkpoint_mse[3][1]));  // job 3 trains 1 epoch only
  EXPECT_EQ(together.steps, 3 * (600 / 100));              // the longest job: 3 epochs of pool 0
}

INSTANTIATE_TEST_SUITE_P(Engines, BatchedFitByEngine, ::testing::Values(FitEngine::Kernel, FitEngine::Torch),
                         [](const ::testing::TestParamInfo<FitEngine>& engine) { return engine.param == FitEngine::Kernel ? std::string("Kernel") : std::string("Torch"); });

TEST(BatchedFit, TheKernelFitsTheSameNetworksAsLibTorch) {
  // Two pools, jobs of different epochs and learning rates (masked steps), checkpoints.
  const std::vector<SamplePool> train{random_pool(700, 1), random_pool(520, 2)}, validation{random_pool(200, 3), random_pool(200, 4)};
  const std::vector<FitJob> jobs{{0, 0, 0.003, 4, 1}, {1, 1, 0.01, 2, 2}, {0, 2, 0.001, 3, 3}, {1, 0, 0.005, 4, 4}};
  for (const Architecture& architecture :
       {Architecture{3, {10}, Activation::Tanh}, Architecture{3, {8, 6}, Activation::Logistic}, Architecture{3, {12}, Activation::Relu}}) {
    FitOptions options{100, {1, 2, 4}, FitEngine::Torch};
    const FitResult torch_fit = fit_batched(architecture, train, validation, jobs, options);
    options.engine = FitEngine::Kernel;
    const FitResult kernel_fit = fit_batched(architecture, train, validation, jobs, options);
    EXPECT_EQ(kernel_fit.steps, torch_fit.steps);
    EXPECT_TRUE(torch::allclose(kernel_fit.networks.flat(), torch_fit.networks.flat(), 1e-3, 1e-4)) << architecture.name();
    StackedMlp initial(architecture, static_cast<std::int64_t>(jobs.size()));
    for (std::size_t k = 0; k < jobs.size(); ++k) initial.initialize(static_cast<std::int64_t>(k), jobs[k].init_seed);
    EXPECT_FALSE(torch::allclose(kernel_fit.networks.flat(), initial.flat(), 1e-2, 1e-2));  // they trained
    for (std::size_t k = 0; k < jobs.size(); ++k)
      for (std::size_t e = 0; e < 3; ++e) {
        if (std::isnan(torch_fit.checkpoint_mse[k][e])) {
          EXPECT_TRUE(std::isnan(kernel_fit.checkpoint_mse[k][e])) << architecture.name() << " job " << k;
        } else {
          EXPECT_NEAR(kernel_fit.checkpoint_mse[k][e], torch_fit.checkpoint_mse[k][e], 1e-5 + 1e-3 * torch_fit.checkpoint_mse[k][e])
              << architecture.name() << " job " << k << " checkpoint " << e;
        }
      }
  }
}

TEST(BatchedFit, LearnsAndScoresOnValidation) {
  const std::vector<SamplePool> train{random_pool(2000, 3)}, validation{random_pool(500, 4)};
  const FitResult fit = fit_batched({3, {16}, Activation::Tanh}, train, validation, {{0, 2, 0.01, 20, 1}}, {50, {1, 20}});
  EXPECT_LT(fit.checkpoint_mse[0][1], fit.checkpoint_mse[0][0]);
  EXPECT_LT(fit.checkpoint_mse[0][1], 1e-3);  // 1 - x is linear: easy
  const auto mse = networks_mse(fit.networks, validation, {0}, {2});
  EXPECT_NEAR(mse[0], fit.checkpoint_mse[0][1], 1e-9);
}

TEST(BatchedAdam, MatchesTorchAdamOnOneNetwork) {
  torch::manual_seed(5);
  const torch::Tensor x = torch::rand({64, 4}), y = torch::rand({64});
  StackedMlp ours({4, {8}, Activation::Relu}, 1);
  ours.initialize(0, 3);
  torch::Tensor reference = ours.flat().clone().requires_grad_(true);
  ours.flat().set_requires_grad(true);
  BatchedAdam adam(ours.flat(), torch::tensor({0.01}));
  torch::optim::Adam torch_adam({reference}, torch::optim::AdamOptions(0.01));
  StackedMlp view({4, {8}, Activation::Relu}, 1);
  for (int step = 0; step < 25; ++step) {
    adam.zero_grad();
    (ours.forward(x.unsqueeze(0)) - y.unsqueeze(0)).pow(2).mean().backward();
    adam.step(torch::tensor({true}));
    torch_adam.zero_grad();
    view.flat() = reference;
    (view.forward(x.unsqueeze(0)) - y.unsqueeze(0)).pow(2).mean().backward();
    torch_adam.step();
  }
  EXPECT_TRUE(torch::allclose(ours.flat(), reference, 1e-6, 1e-6));
}

TEST(BatchedAdam, InactiveNetworksDoNotMove) {
  StackedMlp nets({2, {3}, Activation::Logistic}, 2);
  nets.initialize(0, 1);
  nets.initialize(1, 2);
  const torch::Tensor before = nets.flat().clone();
  nets.flat().set_requires_grad(true);
  BatchedAdam adam(nets.flat(), torch::tensor({0.1, 0.1}));
  for (int step = 0; step < 3; ++step) {
    adam.zero_grad();
    nets.forward(torch::rand({2, 5, 2})).pow(2).sum().backward();
    adam.step(torch::tensor({true, false}));
  }
  EXPECT_FALSE(torch::equal(nets.flat()[0], before[0]));
  EXPECT_TRUE(torch::equal(nets.flat()[1], before[1]));
}

TEST(BatchedFit, PooledLayoutEqualsSeparateRuns) {
  // Two jobs per pool, pool-major: LibTorch's pooled first layer is used.
  const std::vector<SamplePool> pools{random_pool(500, 5), random_pool(400, 6)};
  const std::vector<FitJob> jobs{{0, 0, 0.01, 2, 1}, {0, 2, 0.05, 3, 2}, {1, 1, 0.02, 3, 3}, {1, 0, 0.1, 1, 4}};
  const Architecture architecture{3, {7}, Activation::Tanh};
  const FitOptions options{100, {1, 3}, FitEngine::Torch};
  const FitResult together = fit_batched(architecture, pools, pools, jobs, options);
  const FitResult separately = fit_separately(architecture, pools, pools, jobs, options);
  EXPECT_TRUE(torch::allclose(together.networks.flat(), separately.networks.flat(), 1e-5, 1e-6));
  for (std::size_t k = 0; k < jobs.size(); ++k)
    for (std::size_t c = 0; c < 2; ++c)
      if (!std::isnan(separately.checkpoint_mse[k][c])) {
        EXPECT_NEAR(together.checkpoint_mse[k][c], separately.checkpoint_mse[k][c], 1e-6);
      }
}

TEST(StackedMlp, PooledForwardAgreesWithPerNetwork) {
  for (const std::vector<int>& hidden : {std::vector<int>{5}, std::vector<int>{4, 3}}) {
    StackedMlp nets({3, hidden, Activation::Relu}, 6);
    for (int k = 0; k < 6; ++k) nets.initialize(k, static_cast<std::uint64_t>(k) + 1);
    const torch::Tensor x = torch::rand({2, 9, 3});  // 2 pools of 3 networks each
    EXPECT_TRUE(torch::allclose(nets.forward_pooled(x), nets.forward(x.repeat_interleave(3, 0)), 1e-6, 1e-6));
  }
}

TEST(StackedMlp, SharedAndPerNetworkForwardAgree) {
  StackedMlp nets({3, {5, 4}, Activation::Tanh}, 4);
  for (int k = 0; k < 4; ++k) nets.initialize(k, static_cast<std::uint64_t>(k) + 10);
  const torch::Tensor x = torch::rand({7, 3});
  EXPECT_TRUE(torch::allclose(nets.forward_shared(x), nets.forward(x.unsqueeze(0).expand({4, 7, 3}).contiguous()), 1e-6, 1e-6));
  // Initialisation depends on the seed alone.
  StackedMlp other({3, {5, 4}, Activation::Tanh}, 1);
  other.initialize(0, 12);
  EXPECT_TRUE(torch::equal(other.flat()[0], nets.flat()[2]));
}

// Against an MLP written out with plain tensor ops, network by network: h = act(h W_l + b_l)
// through the hidden layers, then a linear output. The stacked forms must agree with it, not
// only with each other.
TEST(StackedMlp, EveryForwardIsAPlainMlpPerNetwork) {
  for (const Activation activation : {Activation::Tanh, Activation::Relu, Activation::Logistic}) {
    StackedMlp nets({3, {5, 4}, activation}, 4);
    for (int k = 0; k < 4; ++k) nets.initialize(k, static_cast<std::uint64_t>(k) + 20);
    ASSERT_EQ(nets.weight(0).sizes(), (std::vector<std::int64_t>{4, 3, 5}));
    ASSERT_EQ(nets.weight(2).sizes(), (std::vector<std::int64_t>{4, 4, 1}));
    auto plain = [&](int k, const torch::Tensor& input) {  // [B, 3] -> [B]
      torch::Tensor h = input;
      for (int l = 0; l < nets.layers(); ++l) {
        const torch::Tensor z = torch::matmul(h, nets.weight(l)[k]) + nets.bias(l)[k];
        if (l + 1 == nets.layers()) return z.squeeze(1);
        h = activation == Activation::Tanh ? torch::tanh(z) : activation == Activation::Relu ? torch::relu(z) : torch::sigmoid(z);
      }
      return h;
    };
    const torch::Tensor x = torch::rand({4, 6, 3}) * 2 - 1;
    std::vector<torch::Tensor> own, shared, pooled;
    for (int k = 0; k < 4; ++k) {
      own.push_back(plain(k, x[k]));
      shared.push_back(plain(k, x[0]));
      pooled.push_back(plain(k, x[k / 2]));  // 2 pools: networks 0-1 read batch 0, 2-3 batch 1
    }
    const std::string name = activation_name(activation);
    EXPECT_TRUE(torch::allclose(nets.forward(x), torch::stack(own), 1e-5, 1e-6)) << name;
    EXPECT_TRUE(torch::allclose(nets.forward_shared(x[0]), torch::stack(shared), 1e-5, 1e-6)) << name;
    EXPECT_TRUE(torch::allclose(nets.forward_pooled(x.slice(0, 0, 2)), torch::stack(pooled), 1e-5, 1e-6)) << name;
    EXPECT_FALSE(torch::allclose(own[0], own[1], 1e-3, 1e-3));  // the networks differ, so the checks mean something
  }
}

}  // namespace
}  // namespace game
