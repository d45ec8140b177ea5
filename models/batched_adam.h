#pragma once
// Adam (Kingma & Ba 2015, with the defaults scikit-learn and torch use: beta1 0.9, beta2 0.999,
// eps 1e-8) over a [K, P] parameter tensor whose rows are K independent networks. Each network
// has its own learning rate and step count, and a mask says which networks take a step: a
// masked network's parameters and moments stay exactly as they are. So one BatchedAdam over K
// networks computes what K separate Adam runs would, even when the networks train for
// different numbers of steps or with different learning rates. The update is torch's Adam:
//   m = b1 m + (1 - b1) g;  v = b2 v + (1 - b2) g^2
//   p -= lr / (1 - b1^t) * m / (sqrt(v) / sqrt(1 - b2^t) + eps)

#include <torch/types.h>

namespace game {

class BatchedAdam {
 public:
  // `parameters`: [K, P], a leaf with gradients; `learning_rates`: [K].
  BatchedAdam(torch::Tensor parameters, const torch::Tensor& learning_rates, double beta1 = 0.9, double beta2 = 0.999, double eps = 1e-8);

  // One step, from parameters.grad(), for the networks where `active` ([K] bool) is true.
  void step(const torch::Tensor& active);
  void zero_grad();

 private:
  torch::Tensor parameters_, first_moment_, second_moment_;
  torch::Tensor learning_rates_;  // [K] float64
  torch::Tensor steps_;           // [K] float64
  double beta1_, beta2_, eps_;
};

}  // namespace game
