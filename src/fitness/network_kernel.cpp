#include "fitness/network_kernel.h"

#include <algorithm>
#include <cmath>

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define GAME_KERNEL_X86 1
#include <immintrin.h>
#endif

#define GAME_KERNEL_INLINE inline __attribute__((always_inline))

namespace game {

namespace {

// The same source compiled three times: plain x86-64 (SSE2), AVX2 + FMA, AVX-512; the
// machine's best is picked at run time.
#define GAME_KERNEL_ISA 0
namespace generic {
#include "fitness/network_kernel_body.inc"
}  // namespace generic

#ifdef GAME_KERNEL_X86
#pragma GCC push_options
#pragma GCC target("arch=x86-64-v3")
#undef GAME_KERNEL_ISA
#define GAME_KERNEL_ISA 256
namespace avx2 {
#include "fitness/network_kernel_body.inc"
}  // namespace avx2
#pragma GCC pop_options

#pragma GCC push_options
#pragma GCC target("arch=x86-64-v4,prefer-vector-width=512")
#undef GAME_KERNEL_ISA
#define GAME_KERNEL_ISA 512
namespace avx512 {
#include "fitness/network_kernel_body.inc"
}  // namespace avx512
#pragma GCC pop_options
#endif

using ErrorsFn = void (*)(const KernelNetwork*, int, const std::vector<int>&, const float*, const float*, std::int64_t, std::int64_t,
                          double*, KernelScratch&);
using ActivateFn = void (*)(Activation, float*, std::int64_t);

struct Dispatch {
  ErrorsFn errors = generic::errors;
  ActivateFn activate = generic::activate;
  const char* name = "x86-64";
  Dispatch() {
#ifdef GAME_KERNEL_X86
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl") &&
        __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512cd")) {
      errors = avx512::errors;
      activate = avx512::activate;
      name = "avx512";
    } else if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) {
      errors = avx2::errors;
      activate = avx2::activate;
      name = "avx2";
    }
#endif
  }
};

const Dispatch& dispatch() {
  static const Dispatch d;
  return d;
}

}  // namespace

void network_errors(const KernelNetwork* networks, int m, const std::vector<int>& state, const float* states, const float* next_states,
                    std::int64_t n, std::int64_t stride, double* sse, KernelScratch& scratch) {
  dispatch().errors(networks, m, state, states, next_states, n, stride, sse, scratch);
}

void kernel_activate(Activation activation, float* x, std::int64_t n) { dispatch().activate(activation, x, n); }

const char* kernel_target() { return dispatch().name; }

}  // namespace game
