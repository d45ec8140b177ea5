#include "models/train_kernel.h"

#include <algorithm>
#include <cmath>

#include "models/simd_target.h"

namespace game {

namespace {

#define GAME_KERNEL_BODY "models/train_kernel_body.inc"
#include "models/simd_compile.inc"

}  // namespace

TrainShape train_shape(Activation activation, const std::vector<int>& widths) {
  TrainShape shape;
  shape.activation = activation;
  shape.widths = widths;
  std::size_t columns = 0;
  for (std::size_t l = 0; l + 1 < widths.size(); ++l) {
    shape.weight_offset.push_back(columns);
    columns += static_cast<std::size_t>(widths[l]) * static_cast<std::size_t>(widths[l + 1]);
    shape.bias_offset.push_back(columns);
    columns += static_cast<std::size_t>(widths[l + 1]);
  }
  shape.parameters = columns;
  return shape;
}

AdamStep adam_step(double learning_rate, long t, double beta1, double beta2, double eps) {
  AdamStep step;
  const double steps = static_cast<double>(std::max(1L, t));
  step.bias_correction1 = 1 - std::pow(beta1, steps);
  step.root_correction2 = static_cast<float>(std::sqrt(1 - std::pow(beta2, steps)));
  step.beta1 = static_cast<float>(beta1);
  step.beta2 = static_cast<float>(beta2);
  step.one_minus_beta1 = static_cast<float>(1 - beta1);
  step.one_minus_beta2 = static_cast<float>(1 - beta2);
  step.eps = static_cast<float>(eps);
  return step.at_rate(learning_rate);
}

AdamStep AdamStep::at_rate(double learning_rate) const {
  AdamStep step = *this;
  step.step_size = static_cast<float>(learning_rate / bias_correction1);
  return step;
}

void train_step(const TrainShape& shape, float* parameters, float* first_moment, float* second_moment, const AdamStep& adam,
                const float* inputs, const float* labels, std::int64_t batch, std::int64_t stride, TrainScratch& scratch,
                float* gradient_out) {
  GAME_KERNEL_CALL(step, shape, parameters, first_moment, second_moment, adam, inputs, labels, batch, stride, scratch, gradient_out);
}

}  // namespace game
