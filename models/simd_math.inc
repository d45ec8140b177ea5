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

// p / q for the tanh's denominators (positive, away from zero and infinity): with AVX-512 or
// AVX2 a reciprocal estimate refined by one Newton step (about 2^-22 relative, a few float
// ulp) instead of a division, whose throughput bounds the activation otherwise.
GAME_KERNEL_INLINE vf divide(vf p, vf q) {
#if GAME_KERNEL_ISA == 512
  vf r = reinterpret_cast<vf>(_mm512_maskz_rcp14_ps(static_cast<__mmask16>(0xFFFF), reinterpret_cast<__m512>(q)));
  r = r * (2.0f - q * r);
  return p * r;
#elif GAME_KERNEL_ISA == 256
  vf r = reinterpret_cast<vf>(_mm256_rcp_ps(reinterpret_cast<__m256>(q)));
  r = r * (2.0f - q * r);
  return p * r;
#else
  return p / q;
#endif
}

// Eigen's generic_fast_tanh_float (Eigen/src/Core/MathFunctionsImpl.h): a 13/6 rational
// approximation, accurate to a few ulp on [-c, c] and +-1 outside; x itself near zero.
GAME_KERNEL_INLINE vf fast_tanh(vf a) {
  const vf clamp = splat(7.90531110763549805f);
  vf x = a > clamp ? clamp : a;
  x = x < -clamp ? -clamp : x;
  const vf x2 = x * x;
  vf p = x2 * -2.76076847742355e-16f + 2.00018790482477e-13f;
  p = x2 * p + -8.60467152213735e-11f;
  p = x2 * p + 5.12229709037114e-08f;
  p = x2 * p + 1.48572235717979e-05f;
  p = x2 * p + 6.37261928875436e-04f;
  p = x2 * p + 4.89352455891786e-03f;
  p = x * p;
  vf q = x2 * 1.19825839466702e-06f + 1.18534705686654e-04f;
  q = x2 * q + 2.26843463243900e-03f;
  q = x2 * q + 4.89352518554385e-03f;
  const vf r = divide(p, q);
  return x2 < 0.0004f * 0.0004f ? a : r;  // |a| < 0.0004, with one comparison
}

enum class Act { Logistic, Tanh, Relu };

template <Act A>
GAME_KERNEL_INLINE vf activate(vf x) {
  if constexpr (A == Act::Tanh) return fast_tanh(x);
  else if constexpr (A == Act::Logistic) return 0.5f * fast_tanh(0.5f * x) + 0.5f;
  else return x > 0.0f ? x : splat(0.0f);
}

