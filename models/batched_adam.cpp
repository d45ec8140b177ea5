#include "models/batched_adam.h"

#include <torch/torch.h>

namespace game {

BatchedAdam::BatchedAdam(torch::Tensor parameters, const torch::Tensor& learning_rates, double beta1, double beta2, double eps)
    : parameters_(std::move(parameters)),
      first_moment_(torch::zeros_like(parameters_)),
      second_moment_(torch::zeros_like(parameters_)),
      learning_rates_(learning_rates.to(torch::kFloat64).reshape({-1})),
      steps_(torch::zeros_like(learning_rates_)),
      beta1_(beta1),
      beta2_(beta2),
      eps_(eps) {}

void BatchedAdam::zero_grad() {
  if (parameters_.grad().defined()) parameters_.mutable_grad().zero_();
}

void BatchedAdam::step(const torch::Tensor& active) {
  torch::NoGradGuard no_grad;
  const torch::Tensor on = active.to(torch::kFloat64);
  steps_ += on;
  const torch::Tensor t = steps_.clamp_min(1);
  const torch::Tensor step_size = (learning_rates_ / (1 - torch::pow(beta1_, t)) * on).to(torch::kFloat32).unsqueeze(1);
  const torch::Tensor root_correction2 = torch::sqrt(1 - torch::pow(beta2_, t)).to(torch::kFloat32).unsqueeze(1);
  const torch::Tensor& g = parameters_.grad();
  if (on.min().item<double>() == 1.0) {
    first_moment_.mul_(beta1_).add_(g, 1 - beta1_);
    second_moment_.mul_(beta2_).addcmul_(g, g, 1 - beta2_);
  } else {
    // Masked networks keep their moments bit for bit.
    const torch::Tensor on_f = on.to(torch::kFloat32).unsqueeze(1).to(torch::kBool);
    first_moment_.copy_(torch::where(on_f, beta1_ * first_moment_ + (1 - beta1_) * g, first_moment_));
    second_moment_.copy_(torch::where(on_f, beta2_ * second_moment_ + (1 - beta2_) * g * g, second_moment_));
  }
  const torch::Tensor denominator = second_moment_.sqrt().div_(root_correction2).add_(eps_);
  parameters_.sub_(step_size * first_moment_ / denominator);
}

}  // namespace game
