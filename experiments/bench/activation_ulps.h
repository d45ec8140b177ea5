#pragma once
// The kernel's tanh and logistic against double-precision references over every float in
// [-limit, limit], on the kernel code now selected (set_kernel_target): the error bounds
// models/simd_math.inc states, measured exhaustively (the unit test samples every 997th float).

namespace game::bench {

struct ActivationErrors {
  double tanh_ulps = 0, tanh_at = 0;          // the worst distance from std::tanh and where
  double logistic_ulps = 0, logistic_at = 0;  // the same where the logistic is at least 0.25
  double tanh_abs = 0, logistic_abs = 0;      // the worst absolute errors
  double floats = 0;                          // how many floats were checked
};

ActivationErrors measure_activation_errors(float limit);

}  // namespace game::bench
