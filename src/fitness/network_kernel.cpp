#include "fitness/network_kernel.h"

#include <algorithm>
#include <cmath>

#include "models/simd_target.h"

namespace game {

namespace {

#define GAME_KERNEL_BODY "fitness/network_kernel_body.inc"
#include "models/simd_compile.inc"

}  // namespace

void network_errors(const KernelNetwork* networks, int m, const std::vector<int>& state, const float* states, const float* next_states,
                    std::int64_t n, std::int64_t stride, double* sse, KernelScratch& scratch) {
  GAME_KERNEL_CALL(errors, networks, m, state, states, next_states, n, stride, sse, scratch);
}

void kernel_activate(Activation activation, float* x, std::int64_t n) { GAME_KERNEL_CALL(activate, activation, x, n); }

void kernel_fma_peak(long iterations, double* flops) { GAME_KERNEL_CALL(fma_peak, iterations, flops); }

}  // namespace game
