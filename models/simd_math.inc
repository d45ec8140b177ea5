// SIMD values and activations for the kernels compiled once per instruction set (the fitness
// kernel, the training kernel): included at the top of each per-ISA namespace, under the
// #pragma GCC target that GAME_KERNEL_ISA names (512, 256 or 0). Everything is inline.

// One native vector of kW floats (AVX-512 16, AVX2 8, SSE 4) as a value, with GCC vector
// extensions: the accumulators below stay in registers, and every operation maps to one
// instruction of the target (a wider type would be split, and its compares and selects
// scalarised, on the narrower targets).
#if GAME_KERNEL_ISA == 512
constexpr int kW = 16;
#elif GAME_KERNEL_ISA == 256
constexpr int kW = 8;
#else
constexpr int kW = 4;
#endif
typedef float vf __attribute__((vector_size(4 * kW)));
typedef float vfu __attribute__((vector_size(4 * kW), aligned(4), may_alias));
typedef double vd __attribute__((vector_size(4 * kW)));  // kW / 2 doubles
typedef int vi __attribute__((vector_size(4 * kW)));

GAME_KERNEL_INLINE vf load(const float* p) { return *reinterpret_cast<const vfu*>(p); }
GAME_KERNEL_INLINE void store(float* p, vf v) { *reinterpret_cast<vfu*>(p) = v; }
GAME_KERNEL_INLINE vf splat(float x) { return vf{} + x; }

// The low and high halves of a float vector as doubles.
GAME_KERNEL_INLINE vd low_half(vf e) {
#if GAME_KERNEL_ISA == 512
  return __builtin_convertvector(__builtin_shufflevector(e, e, 0, 1, 2, 3, 4, 5, 6, 7), vd);
#elif GAME_KERNEL_ISA == 256
  return __builtin_convertvector(__builtin_shufflevector(e, e, 0, 1, 2, 3), vd);
#else
  return __builtin_convertvector(__builtin_shufflevector(e, e, 0, 1), vd);
#endif
}
GAME_KERNEL_INLINE vd high_half(vf e) {
#if GAME_KERNEL_ISA == 512
  return __builtin_convertvector(__builtin_shufflevector(e, e, 8, 9, 10, 11, 12, 13, 14, 15), vd);
#elif GAME_KERNEL_ISA == 256
  return __builtin_convertvector(__builtin_shufflevector(e, e, 4, 5, 6, 7), vd);
#else
  return __builtin_convertvector(__builtin_shufflevector(e, e, 2, 3), vd);
#endif
}

// min(a, limit) and max(a, limit) in one instruction each, where a NaN in `a` stays NaN: the x86
// min and max return their second operand when either is NaN. (GCC turns the same written as
// a compare and select into two instructions; for AVX-512 the builtin behind _mm512_min_ps,
// whose undefined pass-through operand -Wall warns of.) The activations clamp with them, so
// tanh(NaN) is NaN as std::tanh gives it.
GAME_KERNEL_INLINE vf min_keeping_nan(vf a, vf limit) {
#if GAME_KERNEL_ISA == 512
  return reinterpret_cast<vf>(__builtin_ia32_minps512_mask(reinterpret_cast<__v16sf>(limit), reinterpret_cast<__v16sf>(a), __v16sf{},
                                                           static_cast<__mmask16>(0xFFFF), _MM_FROUND_CUR_DIRECTION));
#elif GAME_KERNEL_ISA == 256
  return reinterpret_cast<vf>(_mm256_min_ps(reinterpret_cast<__m256>(limit), reinterpret_cast<__m256>(a)));
#elif defined(GAME_KERNEL_X86)
  return reinterpret_cast<vf>(_mm_min_ps(reinterpret_cast<__m128>(limit), reinterpret_cast<__m128>(a)));
#else
  return limit < a ? limit : a;
#endif
}
GAME_KERNEL_INLINE vf max_keeping_nan(vf a, vf limit) {
#if GAME_KERNEL_ISA == 512
  return reinterpret_cast<vf>(__builtin_ia32_maxps512_mask(reinterpret_cast<__v16sf>(limit), reinterpret_cast<__v16sf>(a), __v16sf{},
                                                           static_cast<__mmask16>(0xFFFF), _MM_FROUND_CUR_DIRECTION));
#elif GAME_KERNEL_ISA == 256
  return reinterpret_cast<vf>(_mm256_max_ps(reinterpret_cast<__m256>(limit), reinterpret_cast<__m256>(a)));
#elif defined(GAME_KERNEL_X86)
  return reinterpret_cast<vf>(_mm_max_ps(reinterpret_cast<__m128>(limit), reinterpret_cast<__m128>(a)));
#else
  return limit > a ? limit : a;
#endif
}

// tanh(x) = x P(x^2) / Q(x^2) on |x| <= c: a 9/8 rational of our own fit (tools/fit_tanh.py: a
// Lawson-weighted least-squares fit of the error in ulps on [0, 8.3], 0.15 ulp in exact
// arithmetic, then each float coefficient moved by a few ulp to lower the worst error of the
// float evaluation). Four FMAs a polynomial where Eigen's 13/6 takes six and three, and the
// input clamped where that rational's output was: 11 vector operations and a division, where
// it took 14. A true division on every instruction set: on Zen 3 (AVX2) and Zen 4 (AVX-512)
// it measured faster than a reciprocal estimate and its Newton step (bench_fitness: AVX-512
// tanh 0.105 against 0.121 ns), the division unit running beside the FMA pipes, and only the
// true quotient gives exactly 1 at the clamp. Evaluated as x * (P / Q): P(0) = Q(0) = 1, so
// tiny and denormal x keep their precision. x is clamped at c = 8.140625, the largest float
// where the float evaluation gives exactly 1 (with and without FMA) and no smaller x gives
// more: tanh(+-inf) = +-1 as std::tanh
// gives it, and between c and 9.01 (where tanh rounds to 1) the result stays 1, a few ulp from
// tanh. The min and max keep NaN.
// Error against std::tanh over every float in [-40, 40]: at most 5 ulp with FMA (x = 3.971),
// 6 without, 3e-7 absolute; NaN gives NaN, -0 gives -0 (bench_fitness --activation-ulps).
// The logistic is 0.5 + 0.5 tanh(x / 2) with the halvings folded into the coefficients (powers
// of two: every rounding is the tanh's, scaled): 0.5 + x P~(x^2) / Q~(x^2), clamped at 2c, the
// same work as tanh and one addition; at most 3 ulp where it is at least 0.25, 2e-7 absolute
// (x86-64 too); beyond +2c exactly 1, beyond -2c 1.4e-8 where the addition is fused with the
// product before it (FMA: 0.5 - 0.5 c P / Q unrounded), 0 without FMA.
template <bool kLogistic>
GAME_KERNEL_INLINE vf rational_tanh(vf a) {
  constexpr float s = kLogistic ? 0.25f : 1.0f;  // x^2 -> (x / 2)^2 = x^2 / 4
  constexpr float p_factor = kLogistic ? 0.25f : 1.0f;  // 0.5 tanh(x / 2) = x (P / 4) / Q
  constexpr float clamp = 8.140625f * (kLogistic ? 2.0f : 1.0f);
  const vf x = max_keeping_nan(min_keeping_nan(a, splat(clamp)), splat(-clamp));
  const vf x2 = x * x;
  vf p = x2 * (1.45988777e-08f * s * s * s * s * p_factor) + 2.14720385e-05f * s * s * s * p_factor;
  p = x2 * p + 0.00354690617f * s * s * p_factor;
  p = x2 * p + 0.134239465f * s * p_factor;
  p = x2 * p + 1.0f * p_factor;
  vf q = x2 * (8.27467886e-07f * s * s * s * s) + 0.000337028498f * s * s * s;
  q = x2 * q + 0.026071284f * s * s;
  q = x2 * q + 0.467572719f * s;
  q = x2 * q + 1.0f;
  const vf r = x * (p / q);
  if constexpr (kLogistic) return r + 0.5f;
  else return r;
}

enum class Act { Logistic, Tanh, Relu };

template <Act A>
GAME_KERNEL_INLINE vf activate(vf x) {
  if constexpr (A == Act::Tanh) return rational_tanh<false>(x);
  else if constexpr (A == Act::Logistic) return rational_tanh<true>(x);
  else return x > 0.0f ? x : splat(0.0f);
}

