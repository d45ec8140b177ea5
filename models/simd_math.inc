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

// p / q for the activations' denominators (positive, away from zero and infinity). With AVX2 a
// true division: on Zen 3 it measured faster than a reciprocal estimate and its Newton step
// (0.32 against 0.35 ns a tanh, the division unit running beside the FMA pipes); with AVX-512,
// whose 16-wide division is slow on Intel's cores, rcp14 and one Newton step (about 2^-22
// relative, a few float ulp).
GAME_KERNEL_INLINE vf divide(vf p, vf q) {
#if GAME_KERNEL_ISA == 512
  vf r = reinterpret_cast<vf>(_mm512_maskz_rcp14_ps(static_cast<__mmask16>(0xFFFF), reinterpret_cast<__m512>(q)));
  r = r * (2.0f - q * r);
  return p * r;
#else
  return p / q;
#endif
}

// tanh(x) = x P(x^2) / Q(x^2): the 13/6 rational of Eigen's generic_fast_tanh_float
// (Eigen/src/Core/MathFunctionsImpl.h), its coefficients, evaluated as x * (P / Q) rather than
// (x P) / Q: the quotient is about 1 near zero, so tiny and denormal x keep their precision
// without Eigen's compare and select for |x| < 0.0004 (104 ulp at x = 2e-38 without it).
// Saturation is exact: x^2 is clamped at 9.9375^2 (one min, as x^2 is even: the same as
// clamping x, one instruction less), where the rational exceeds 1 by 6 ulp with and without
// FMA, so beyond it x * P / Q only grows past 1, and the result is clamped at +-1 (one min and
// one max, NaN kept): tanh(+-inf) = +-1 as std::tanh gives it; between 7.9 and 9.9 the rational
// lies within a few ulp of 1, as tanh does.
// Error against std::tanh over every float in [-40, 40]: at most 5 ulp with FMA (x = 3.59), 7
// without, 3e-7 absolute; NaN gives NaN, -0 gives -0.
// The logistic is 0.5 + 0.5 tanh(x / 2) with the halvings folded into the coefficients (exact:
// powers of two): 0.5 + clamp(x P~(x^2) / Q~(x^2), +-0.5), the same work as tanh; error at most
// 3e-7 absolute, 3 ulp where it is at least 0.25 (4 without FMA); exactly 0 and 1 beyond +-19.9.
template <bool kLogistic>
GAME_KERNEL_INLINE vf rational_tanh(vf a) {
  constexpr float s = kLogistic ? 0.25f : 1.0f;  // x^2 -> (x / 2)^2 = x^2 / 4
  constexpr float half = kLogistic ? 0.5f : 1.0f;
  constexpr float clamp = 9.9375f / (kLogistic ? 0.5f : 1.0f), limit = half;
  const vf x = a;
  const vf x2 = min_keeping_nan(x * x, splat(clamp * clamp));  // exact: 159/16 and 159/8 squared
  // P(x^2) times 0.5 * 0.5 for the logistic (its tanh's argument and its result halved)
  vf p = x2 * (-2.76076847742355e-16f * s * s * s * s * s * s * half * half) + 2.00018790482477e-13f * s * s * s * s * s * half * half;
  p = x2 * p + -8.60467152213735e-11f * s * s * s * s * half * half;
  p = x2 * p + 5.12229709037114e-08f * s * s * s * half * half;
  p = x2 * p + 1.48572235717979e-05f * s * s * half * half;
  p = x2 * p + 6.37261928875436e-04f * s * half * half;
  p = x2 * p + 4.89352455891786e-03f * half * half;
  vf q = x2 * (1.19825839466702e-06f * s * s * s) + 1.18534705686654e-04f * s * s;
  q = x2 * q + 2.26843463243900e-03f * s;
  q = x2 * q + 4.89352518554385e-03f;
  const vf r = max_keeping_nan(min_keeping_nan(x * divide(p, q), splat(limit)), splat(-limit));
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

