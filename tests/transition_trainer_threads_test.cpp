// The grid search fits its architectures side by side on LibTorch's thread count; the bank,
// the CV table and the test MSEs must be the same, bit for bit, on one thread and on several.

#include <gtest/gtest.h>

#include <ATen/Parallel.h>
#include <torch/torch.h>

#include "models/transition_trainer.h"
#include "test_support.h"

namespace game {
namespace {

TrainedBank train_on(int threads, const TransitionDataset& data, const GridSpec& grid) {
  const int before = at::get_num_threads();
  at::set_num_threads(threads);
  TrainedBank trained = train_transition_bank(data, {grid, 2, 0.2, 3});
  EXPECT_EQ(at::get_num_threads(), threads);  // the trainer gives the caller's count back
  at::set_num_threads(before);
  return trained;
}

TEST(TransitionTrainerThreads, OneThreadAndThreeGiveTheSameBank) {
  GridSpec grid;
  grid.hidden_layers = {{6}, {3, 3}, {5}};
  grid.activations = {Activation::Tanh, Activation::Relu};
  grid.learning_rates = {0.01, 0.05};
  grid.epochs = {2, 4};
  grid.batch_size = 40;
  grid.max_tuples_per_action = 0;
  const TransitionDataset data = testing::linear_dataset(800, 2);
  const TrainedBank one = train_on(1, data, grid), three = train_on(3, data, grid);
  ASSERT_EQ(one.networks.size(), three.networks.size());
  for (std::size_t i = 0; i < one.networks.size(); ++i) {
    EXPECT_EQ(one.networks[i].test_mse, three.networks[i].test_mse);
    EXPECT_EQ(one.networks[i].cv_mse, three.networks[i].cv_mse);
    EXPECT_EQ(one.networks[i].chosen.hidden, three.networks[i].chosen.hidden);
    EXPECT_EQ(one.networks[i].chosen.learning_rate, three.networks[i].chosen.learning_rate);
  }
  EXPECT_EQ(one.report["cv_results"], three.report["cv_results"]);
  ASSERT_EQ(one.bank.groups().size(), three.bank.groups().size());
  for (std::size_t g = 0; g < one.bank.groups().size(); ++g) {
    EXPECT_EQ(one.bank.groups()[g].outputs, three.bank.groups()[g].outputs);
    EXPECT_TRUE(torch::equal(one.bank.groups()[g].networks.flat(), three.bank.groups()[g].networks.flat()));
  }
}

}  // namespace
}  // namespace game
