#pragma once
// Eigen's own packet tanh and logistic (Eigen::ArrayXf::tanh(), logistic()), in place over n
// floats: the bench measures the kernel's activations beside them. Compiled twice
// (experiments/bench/CMakeLists.txt): for plain x86-64, and with AVX2 + FMA where the machine
// has them.

#include <cstdint>

namespace game::bench {

namespace eigen_x86_64 {
void tanh(float* x, std::int64_t n);
void logistic(float* x, std::int64_t n);
}  // namespace eigen_x86_64

namespace eigen_avx2 {
void tanh(float* x, std::int64_t n);
void logistic(float* x, std::int64_t n);
}  // namespace eigen_avx2

}  // namespace game::bench
