// Compiles the kernel body GAME_KERNEL_BODY (a quoted path, #defined before this is included)
// three times, each in its own namespace under its own #pragma GCC target: generic:: (plain
// x86-64), avx2:: (AVX2 + FMA) and avx512::; GAME_KERNEL_ISA says which to the body (512, 256
// or 0: GCC's C++ front end does not set __AVX512F__ and friends for a pragma). Where the
// compiler is not GCC on x86-64 only generic:: exists and GAME_KERNEL_X86 is undefined.
// The caller picks one by kernel_isa() (models/simd_target.h).

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define GAME_KERNEL_X86 1
#include <immintrin.h>
#endif

#ifndef GAME_KERNEL_INLINE
#define GAME_KERNEL_INLINE inline __attribute__((always_inline))
#endif

#undef GAME_KERNEL_ISA
#define GAME_KERNEL_ISA 0
namespace generic {
#include GAME_KERNEL_BODY
}  // namespace generic

#ifdef GAME_KERNEL_X86
#pragma GCC push_options
#pragma GCC target("arch=x86-64-v3")
#undef GAME_KERNEL_ISA
#define GAME_KERNEL_ISA 256
namespace avx2 {
#include GAME_KERNEL_BODY
}  // namespace avx2
#pragma GCC pop_options

#pragma GCC push_options
#pragma GCC target("arch=x86-64-v4,prefer-vector-width=512")
#undef GAME_KERNEL_ISA
#define GAME_KERNEL_ISA 512
namespace avx512 {
#include GAME_KERNEL_BODY
}  // namespace avx512
#pragma GCC pop_options
#endif

// GAME_KERNEL_CALL(fn, args...): in a function returning void, calls fn of the namespace
// kernel_isa() names (reading the choice once).
#ifdef GAME_KERNEL_X86
#define GAME_KERNEL_CALL(fn, ...)                           \
  switch (kernel_isa()) {                                   \
    case SimdIsa::Avx512: return avx512::fn(__VA_ARGS__);   \
    case SimdIsa::Avx2: return avx2::fn(__VA_ARGS__);       \
    case SimdIsa::X86_64: return generic::fn(__VA_ARGS__);  \
  }
#else
#define GAME_KERNEL_CALL(fn, ...) return generic::fn(__VA_ARGS__)
#endif
