#pragma once
// Which instruction set the plain-loop kernels (the fitness's, the training's) run: each is
// compiled for plain x86-64 (SSE2), AVX2 + FMA and AVX-512 (models/simd_compile.inc), and the
// best this CPU supports is picked once, at first use, for all of them.

#include <string>
#include <vector>

namespace game {

enum class SimdIsa { X86_64 = 0, Avx2 = 256, Avx512 = 512 };

// The code the kernels run now.
SimdIsa kernel_isa();
// "avx512", "avx2" or "x86-64": the name of kernel_isa().
const char* kernel_target();
// The targets this CPU can run, plainest first; for tests and benchmarks, switching to one of
// them (false if it cannot run here). Not for use while other threads are in a kernel.
std::vector<std::string> kernel_targets();
bool set_kernel_target(const std::string& name);

}  // namespace game
