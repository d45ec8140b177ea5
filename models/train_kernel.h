#pragma once
// The transition networks' training step without LibTorch: one network's forward pass on a
// minibatch, its mean-squared-error gradient by hand-written backpropagation, and Adam, on
// plain float arrays.
//
// Why: the networks are tiny (4-20-1 for Mountain Car), so a LibTorch step is mostly dispatch
// and autograd bookkeeping (a profile of `models train` put 60% of its time in LibTorch's own
// dispatch and elementwise code and 15% in the GEMMs). Here the minibatch is laid out column
// by column, so every layer is a loop of SIMD multiply-adds over the batch with the
// activation applied in registers (the fitness kernel's vectorised tanh, models/simd_math.inc),
// compiled for AVX-512, AVX2 + FMA and plain x86-64 and picked at run time
// (models/simd_target.h). The arithmetic is torch's Adam on the same loss
// (sum over networks of the mean squared error); the results agree with the LibTorch path
// (FitEngine::Torch) up to float rounding.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "models/activation.h"

namespace game {

// One architecture's parameters in a network's row, as StackedMlp lays them out: layer l's
// weights [in_l][out_l] row-major at weight_offset[l], then its out_l biases at bias_offset[l].
struct TrainShape {
  Activation activation = Activation::Tanh;
  std::vector<int> widths;  // inputs, hidden..., 1
  std::vector<std::size_t> weight_offset, bias_offset;
  std::size_t parameters = 0;
  int layers() const { return static_cast<int>(widths.size()) - 1; }
};

TrainShape train_shape(Activation activation, const std::vector<int>& widths);

// Torch's Adam for one step t of one network:
//   m = b1 m + (1 - b1) g;  v = b2 v + (1 - b2) g^2;  p -= step_size * m / (sqrt(v) / root_correction2 + eps)
// with step_size = lr / (1 - b1^t) and root_correction2 = sqrt(1 - b2^t).
struct AdamStep {
  float step_size = 0;
  float root_correction2 = 1;
  // The constants as torch's float ops see them (1 - b computed in double, then rounded).
  float beta1 = 0.9f, beta2 = 0.999f, one_minus_beta1 = 0.1f, one_minus_beta2 = 0.001f, eps = 1e-8f;
  double bias_correction1 = 1;  // 1 - b1^t
  // The same step t at another learning rate (every network taking its t-th step shares the rest).
  AdamStep at_rate(double learning_rate) const;
};
AdamStep adam_step(double learning_rate, long t, double beta1 = 0.9, double beta2 = 0.999, double eps = 1e-8);

// Minibatch columns are padded to a multiple of this (every vector width the kernel uses).
constexpr std::int64_t kTrainPad = 16;
inline std::int64_t train_padded(std::int64_t n) { return (n + kTrainPad - 1) / kTrainPad * kTrainPad; }

// Buffers that grow to the largest network a caller trains; one per thread.
struct TrainScratch {
  std::vector<float> activations, delta_a, delta_b, gradient;
  std::vector<const float*> layer_inputs;
};

// One step of network `parameters` (shape.parameters floats, updated in place, with its Adam
// moments) on the loss mean over b < batch of (prediction_b - labels[b])^2. `inputs` holds the
// minibatch column by column (input i at i * stride, stride = train_padded(batch)); columns
// past `batch` are ignored. If `gradient_out` is given, the loss's gradient (before Adam) is
// copied there: for tests.
void train_step(const TrainShape& shape, float* parameters, float* first_moment, float* second_moment, const AdamStep& adam,
                const float* inputs, const float* labels, std::int64_t batch, std::int64_t stride, TrainScratch& scratch,
                float* gradient_out = nullptr);

}  // namespace game
