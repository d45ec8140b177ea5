// Compiled once per EIGEN_ACTIVATIONS_NAMESPACE (eigen_x86_64, eigen_avx2) with that target's
// flags, so Eigen picks its packet math for it at compile time.
#include "experiments/bench/eigen_activations.h"

#include <Eigen/Core>

namespace game::bench::EIGEN_ACTIVATIONS_NAMESPACE {

void tanh(float* x, std::int64_t n) {
  Eigen::Map<Eigen::ArrayXf> a(x, n);
  a = a.tanh();
}

void logistic(float* x, std::int64_t n) {
  Eigen::Map<Eigen::ArrayXf> a(x, n);
  a = a.logistic();
}

}  // namespace game::bench::EIGEN_ACTIVATIONS_NAMESPACE
