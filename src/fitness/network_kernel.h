#pragma once
// The fitness's inner loop without LibTorch: the squared errors of a target action's m small
// networks over one source action's tuples, on plain float arrays.
//
// Why not torch: the FE is bound by the hidden activations (millions per FE) and a first layer
// whose inputs have at most as many distinct columns as the source task has variables. Here
// (1) the first-layer weight columns of target variables that map to the same source variable
// are summed, so the first layer reads the source columns directly (2 for Mountain Car instead
// of 4); (2) each tile of rows goes through a network's layers while its hidden units stay in
// L1, with the activation applied in registers as the layer is computed; (3) tanh and logistic
// are one vectorised rational each (models/simd_math.inc: a 9/8 rational of our own fit, within 5 ulp
// of tanh); (4) the loops are compiled for AVX-512,
// AVX2 + FMA and plain x86-64, picked at run time (models/simd_target.h); (5) nothing is allocated once the
// caller's scratch has grown to the largest block.
//
// The data layout: for each source action, its tuples' scaled values column by column (source
// variable s at column s * stride), every column padded to a multiple of kTile with zeros.

#include <cstdint>
#include <string>
#include <vector>

#include "models/activation.h"
#include "models/simd_target.h"  // kernel_target(), set_kernel_target()
#include "models/stacked_mlp.h"

namespace game {

// One network in the layout the kernel reads: for layer l, weights [out_l][in_l] (the inputs
// of an output unit side by side) and biases [out_l].
struct KernelNetwork {
  Activation activation = Activation::Tanh;
  std::vector<int> widths;  // inputs, hidden..., 1
  std::vector<float> weights, biases;
  std::vector<std::size_t> weight_offset, bias_offset;  // per layer
  int layers() const { return static_cast<int>(widths.size()) - 1; }
};

// Network `row` of a stack (defined beside MappedFitness, the torch side).
KernelNetwork kernel_network(const StackedMlp& stack, std::int64_t row);

// Buffers that grow to the largest block a caller asks for; one per thread.
struct KernelScratch {
  std::vector<float> folded;  // first-layer weights, folded onto the source columns
  std::vector<float> hidden_a, hidden_b;
  std::vector<const float*> inputs, rows_a, rows_b;
  std::vector<int> used;  // source column -> its place among the inputs
};

// Rows per tile: a multiple of every vector width the kernel uses, and small enough that a
// 60-unit hidden layer's tile (60 x 64 floats, 15 KB) stays in L1 while the next layer reads it
// once per pair of output units. At 256 rows it did not: the Keepaway main job's networks
// (mostly 60-60) ran at 2.09x their roofline on AVX-512 and 1.36x on AVX2, at 64 rows 1.20x
// and 1.12x (bench_fitness, "Keepaway main job's picks"). The sums do not depend on it.
constexpr std::int64_t kKernelTile = 64;
// Rows per call of a fused one-hidden-layer network, which keeps no hidden tile: more rows a
// call amortise its set-up (Mountain Car's ReLU FE on AVX-512: 4-5% slower at 64).
constexpr std::int64_t kFusedTile = 4 * kKernelTile;
inline std::int64_t kernel_padded(std::int64_t n) { return (n + kKernelTile - 1) / kKernelTile * kKernelTile; }

// For j = 0..m-1: sse[j] = sum over the n tuples of (network j's prediction - label)^2 (networks
// [0, m) side by side), where
// the networks' input k is source column state[k] and network j's label is next-state column
// state[j]. `states` and `next_states` hold one source action's tuples, column s at
// s * stride (stride = kernel_padded(n)). The same inputs give the same sums, bit for bit,
// whatever the thread.
void network_errors(const KernelNetwork* networks, int m, const std::vector<int>& state, const float* states, const float* next_states,
                    std::int64_t n, std::int64_t stride, double* sse, KernelScratch& scratch);

// The activation in place over n floats, with the kernel's own code: what the bench's
// activation rate measures.
void kernel_activate(Activation activation, float* x, std::int64_t n);

// `iterations` rounds of independent register-resident vector FMAs in the kernel's instruction
// set, the FLOPs done in *flops: timed by the bench, the FMA peak its roofline prices FLOPs at.
void kernel_fma_peak(long iterations, double* flops);

}  // namespace game
