#include "objectives/bank_step_model.h"

#include <torch/torch.h>

namespace game {

StepModel bank_step_model(const TransitionBank& bank) {
  return [&bank](const std::vector<double>& states, const std::vector<int>& actions, std::vector<double>& next) {
    const auto m = static_cast<std::int64_t>(bank.num_state_variables());
    const auto b = static_cast<std::int64_t>(actions.size());
    torch::NoGradGuard no_grad;
    const torch::Tensor in = torch::from_blob(const_cast<double*>(states.data()), {b, m}, torch::kFloat64).to(torch::kFloat32);
    const torch::Tensor all = bank.predict(in);  // [v, B, m]
    std::vector<std::int64_t> picked(actions.begin(), actions.end());
    const torch::Tensor index = torch::tensor(picked, torch::kInt64);
    const torch::Tensor rows = torch::arange(b, torch::kInt64);
    const torch::Tensor chosen = all.index({index, rows}).to(torch::kFloat64).contiguous();  // [B, m]
    next.assign(chosen.data_ptr<double>(), chosen.data_ptr<double>() + b * m);
  };
}

}  // namespace game
