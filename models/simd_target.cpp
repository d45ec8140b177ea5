#include "models/simd_target.h"

#include <atomic>
#include <cstddef>

namespace game {

namespace {

struct Target {
  const char* name;
  SimdIsa isa;
  bool supported;
};

// The compiled targets, plainest first, and the one in use (the best this CPU runs).
struct Dispatch {
  std::vector<Target> targets;
  std::atomic<std::size_t> chosen{0};
  Dispatch() {
    targets.push_back({"x86-64", SimdIsa::X86_64, true});
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
    __builtin_cpu_init();
    targets.push_back({"avx2", SimdIsa::Avx2, __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")});
    targets.push_back({"avx512", SimdIsa::Avx512,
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

SimdIsa kernel_isa() { return dispatch().current().isa; }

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
