#include "fitness/network_kernel.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>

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

using ErrorsFn = void (*)(const KernelNetwork*, int, const std::vector<int>&, const float*, const float*, std::int64_t, std::int64_t, double*,
                          KernelScratch&);
using ActivateFn = void (*)(Activation, float*, std::int64_t);

struct Target {
  const char* name;
  ErrorsFn errors;
  ActivateFn activate;
  bool supported;
};

// The compiled targets, plainest first, and the one in use (the best this CPU runs).
struct Dispatch {
  std::vector<Target> targets;
  std::atomic<std::size_t> chosen{0};
  Dispatch() {
    targets.push_back({"x86-64", generic::errors, generic::activate, true});
#ifdef GAME_KERNEL_X86
    __builtin_cpu_init();
    targets.push_back({"avx2", avx2::errors, avx2::activate, __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")});
    targets.push_back({"avx512", avx512::errors, avx512::activate,
                       __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl") &&
                           __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512cd")});
#endif
    for (std::size_t i = 0; i < targets.size(); ++i)
      if (targets[i].supported) chosen = i;
  }
  const Target& current() const { return targets[chosen.load(std::memory_order_relaxed)]; }
};

Dispatch& dispatch() {
  static Dispatch d;
  return d;
}

}  // namespace

void network_errors(const KernelNetwork* networks, int m, const std::vector<int>& state, const float* states, const float* next_states,
                    std::int64_t n, std::int64_t stride, double* sse, KernelScratch& scratch) {
  dispatch().current().errors(networks, m, state, states, next_states, n, stride, sse, scratch);
}

void kernel_activate(Activation activation, float* x, std::int64_t n) { dispatch().current().activate(activation, x, n); }

const char* kernel_target() { return dispatch().current().name; }

std::vector<std::string> kernel_targets() {
  std::vector<std::string> out;
  for (const auto& t : dispatch().targets)
    if (t.supported) out.push_back(t.name);
  return out;
}

bool set_kernel_target(const std::string& name) {
  Dispatch& d = dispatch();
  for (std::size_t i = 0; i < d.targets.size(); ++i)
    if (d.targets[i].supported && name == d.targets[i].name) {
      d.chosen = i;
      return true;
    }
  return false;
}

}  // namespace game
