// The training step's code, compiled once per instruction set by train_kernel.cpp through
// models/simd_compile.inc. Layout: a layer's values are [units][stride] floats, the batch
// along the row, so each loop below runs over kW columns at a time.

#include "models/simd_math.inc"

template <Act A>
GAME_KERNEL_INLINE vf derivative_from_output(vf a) {
  if constexpr (A == Act::Tanh) return 1.0f - a * a;
  else if constexpr (A == Act::Logistic) return a * (1.0f - a);
  else return a > 0.0f ? splat(1.0f) : splat(0.0f);
}

// Register blocking: U units x NV vectors of columns per tile of a dense product (U * NV
// accumulators, within the target's registers).
#if GAME_KERNEL_ISA == 512
constexpr int kUnits = 4, kVectors = 3, kGradIn = 4, kGradOut = 4;
#elif GAME_KERNEL_ISA == 256
constexpr int kUnits = 4, kVectors = 2, kGradIn = 2, kGradOut = 4;
#else
constexpr int kUnits = 2, kVectors = 2, kGradIn = 2, kGradOut = 2;
#endif
static_assert(kGradIn * kGradOut == kW, "a gradient block fills one vector of sums");

// Lane sums of kW accumulators at once, as one vector: each level adds the two halves of
// every pair's lanes, 2 shuffles and an add for two accumulators, instead of kW scalar adds
// each. Lane l of acc[0] ends with the sum of accumulator bit_reversed(l).
template <int S>
GAME_KERNEL_INLINE vf fold_pair(vf a, vf b) {
  vi low, high;
  for (int l = 0; l < kW; ++l) {
    low[l] = (l & S) ? kW + l - S : l;  // a's lane l where bit S is clear, b's lane l - S where set
    high[l] = (l & S) ? kW + l : l + S;
  }
#if defined(__clang__)
  // clang has no __builtin_shuffle (its __builtin_shufflevector takes literal lanes only): the
  // same lanes one at a time, for the sanitizer and fuzz builds that use clang.
  vf sum;
  for (int l = 0; l < kW; ++l) sum[l] = (low[l] < kW ? a[low[l]] : b[low[l] - kW]) + (high[l] < kW ? a[high[l]] : b[high[l] - kW]);
  return sum;
#else
  return __builtin_shuffle(a, b, low) + __builtin_shuffle(a, b, high);
#endif
}
template <int S>
GAME_KERNEL_INLINE void fold_all(vf* acc) {
  for (int j = 0; j < S; ++j) acc[j] = fold_pair<S>(acc[2 * j], acc[2 * j + 1]);
  if constexpr (S > 1) fold_all<S / 2>(acc);
}
GAME_KERNEL_INLINE int bit_reversed(int l) {
  int r = 0;
  for (int bit = 1, top = kW / 2; bit < kW; bit *= 2, top /= 2)
    if (l & bit) r |= top;
  return r;
}

// One tile of a dense product: for U units (rows `unit`, clamped into range) and NV vectors of
// columns from c, sum_k weight(unit, k) * in[k][c..], then out[unit][c..] = epilogue(unit, c, sum)
// for the units below `valid`. weight(u, k) = w[u * unit_stride + k * input_stride].
template <int U, int NV, class Epilogue>
GAME_KERNEL_INLINE void dense_tile(const float* in, int n_in, const float* w, std::ptrdiff_t unit_stride, std::ptrdiff_t input_stride,
                                   const int* unit, int valid, float* out, std::int64_t c, std::int64_t stride, const Epilogue& epilogue) {
  vf acc[U][NV];
  for (int u = 0; u < U; ++u)
    for (int v = 0; v < NV; ++v) acc[u][v] = splat(0.0f);
  for (int k = 0; k < n_in; ++k) {
    vf x[NV];
    for (int v = 0; v < NV; ++v) x[v] = load(in + static_cast<std::ptrdiff_t>(k) * stride + c + kW * v);
    for (int u = 0; u < U; ++u) {
      const float wk = w[unit[u] * unit_stride + k * input_stride];
      for (int v = 0; v < NV; ++v) acc[u][v] += wk * x[v];
    }
  }
  for (int u = 0; u < valid; ++u)
    for (int v = 0; v < NV; ++v) {
      const std::int64_t at = c + kW * v;
      store(out + static_cast<std::ptrdiff_t>(unit[u]) * stride + at, epilogue(unit[u], at, acc[u][v]));
    }
}

template <int U, int NV, class Epilogue>
GAME_KERNEL_INLINE void dense(const float* in, int n_in, const float* w, std::ptrdiff_t unit_stride, std::ptrdiff_t input_stride, int n_out,
                              float* out, std::int64_t stride, const Epilogue& epilogue) {
  for (int first = 0; first < n_out; first += U) {
    int unit[U];
    for (int u = 0; u < U; ++u) unit[u] = std::min(first + u, n_out - 1);
    const int valid = std::min(U, n_out - first);
    std::int64_t c = 0;
    for (; c + kW * NV <= stride; c += kW * NV) dense_tile<U, NV>(in, n_in, w, unit_stride, input_stride, unit, valid, out, c, stride, epilogue);
    for (; c < stride; c += kW) dense_tile<U, 1>(in, n_in, w, unit_stride, input_stride, unit, valid, out, c, stride, epilogue);
  }
}

// out[o][c] = act(b[o] + sum_i w[i][o] in[i][c]) for c < stride.
template <Act A>
GAME_KERNEL_INLINE void forward_layer(const float* in, int n_in, const float* w, const float* b, int n_out, float* out, std::int64_t stride) {
  dense<kUnits, kVectors>(in, n_in, w, 1, n_out, n_out, out, stride,
                          [&](int o, std::int64_t, vf sum) { return activate<A>(sum + b[o]); });
}

// g_w[i][o] = sum_c delta[o][c] in[i][c], BI inputs x BO outputs (one vector of sums) a block;
// g_b[o] = sum_c delta[o][c], kW outputs a block.
template <int BI, int BO>
GAME_KERNEL_INLINE void weight_gradients(const float* in, int n_in, int n_out, const float* delta, float* g_w, float* g_b, std::int64_t stride) {
  for (int i0 = 0; i0 < n_in; i0 += BI)
    for (int o0 = 0; o0 < n_out; o0 += BO) {
      const float* x[BI];
      const float* d[BO];
      for (int ii = 0; ii < BI; ++ii) x[ii] = in + static_cast<std::ptrdiff_t>(std::min(i0 + ii, n_in - 1)) * stride;
      for (int oo = 0; oo < BO; ++oo) d[oo] = delta + static_cast<std::ptrdiff_t>(std::min(o0 + oo, n_out - 1)) * stride;
      vf acc[kW];
      for (int a = 0; a < kW; ++a) acc[a] = splat(0.0f);
      for (std::int64_t c = 0; c < stride; c += kW) {
        vf dv[BO];
        for (int oo = 0; oo < BO; ++oo) dv[oo] = load(d[oo] + c);
        for (int ii = 0; ii < BI; ++ii) {
          const vf xv = load(x[ii] + c);
          for (int oo = 0; oo < BO; ++oo) acc[ii * BO + oo] += xv * dv[oo];
        }
      }
      fold_all<kW / 2>(acc);
      for (int l = 0; l < kW; ++l) {
        const int a = bit_reversed(l), i = i0 + a / BO, o = o0 + a % BO;
        if (i < n_in && o < n_out) g_w[static_cast<std::ptrdiff_t>(i) * n_out + o] = acc[0][l];
      }
    }
  for (int o0 = 0; o0 < n_out; o0 += kW) {
    vf acc[kW];
    for (int a = 0; a < kW; ++a) acc[a] = splat(0.0f);
    for (int oo = 0; oo < kW; ++oo) {
      const float* d = delta + static_cast<std::ptrdiff_t>(std::min(o0 + oo, n_out - 1)) * stride;
      for (std::int64_t c = 0; c < stride; c += kW) acc[oo] += load(d + c);
    }
    fold_all<kW / 2>(acc);
    for (int l = 0; l < kW; ++l) {
      const int o = o0 + bit_reversed(l);
      if (o < n_out) g_b[o] = acc[0][l];
    }
  }
}

// For a layer with inputs `in` [n_in][stride], weights w [n_in][n_out] and output deltas
// `delta` [n_out][stride]: its weight and bias gradients into g_w, g_b, and (if delta_in is
// given) the deltas of its inputs, delta_in[i][c] = act'(in[i][c]) sum_o w[i][o] delta[o][c].
template <Act A>
GAME_KERNEL_INLINE void backward_layer(const float* in, int n_in, const float* w, int n_out, const float* delta, float* g_w, float* g_b,
                                       float* delta_in, std::int64_t stride) {
  if (n_out == 1)
    weight_gradients<kW, 1>(in, n_in, n_out, delta, g_w, g_b, stride);
  else
    weight_gradients<kGradIn, kGradOut>(in, n_in, n_out, delta, g_w, g_b, stride);
  if (delta_in == nullptr) return;
  dense<kUnits, kVectors>(delta, n_out, w, n_out, 1, n_in, delta_in, stride, [&](int i, std::int64_t at, vf sum) {
    return sum * derivative_from_output<A>(load(in + static_cast<std::ptrdiff_t>(i) * stride + at));
  });
}

template <Act A>
GAME_KERNEL_INLINE void step_body(const TrainShape& shape, float* p, float* first, float* second, const AdamStep& adam, const float* x,
                                  const float* labels, std::int64_t batch, std::int64_t stride, TrainScratch& s, float* gradient_out) {
  const int layers = shape.layers();
  std::size_t hidden_values = 0;
  int widest = 1;
  for (int l = 1; l < layers; ++l) {
    hidden_values += static_cast<std::size_t>(shape.widths[static_cast<std::size_t>(l)]) * static_cast<std::size_t>(stride);
    widest = std::max(widest, shape.widths[static_cast<std::size_t>(l)]);
  }
  if (s.activations.size() < hidden_values) s.activations.resize(hidden_values);
  const std::size_t delta_size = static_cast<std::size_t>(widest) * static_cast<std::size_t>(stride);
  if (s.delta_a.size() < delta_size) s.delta_a.resize(delta_size);
  if (s.delta_b.size() < delta_size) s.delta_b.resize(delta_size);
  if (s.gradient.size() < shape.parameters) s.gradient.resize(shape.parameters);
  auto width = [&](int l) { return shape.widths[static_cast<std::size_t>(l)]; };
  auto weights = [&](int l) { return p + shape.weight_offset[static_cast<std::size_t>(l)]; };
  auto biases = [&](int l) { return p + shape.bias_offset[static_cast<std::size_t>(l)]; };

  // Forward through the hidden layers; layer l's input is x (l = 0) or hidden layer l - 1.
  std::vector<const float*>& input_of = s.layer_inputs;
  input_of.resize(static_cast<std::size_t>(layers));
  input_of[0] = x;
  float* next = s.activations.data();
  for (int l = 0; l + 1 < layers; ++l) {
    forward_layer<A>(input_of[static_cast<std::size_t>(l)], width(l), weights(l), biases(l), width(l + 1), next, stride);
    input_of[static_cast<std::size_t>(l) + 1] = next;
    next += static_cast<std::ptrdiff_t>(width(l + 1)) * stride;
  }
  // The output and d loss / d output = 2 (prediction - label) / batch, zero past the batch.
  const int last = layers - 1;
  const float* top = input_of[static_cast<std::size_t>(last)];
  const float* w_out = weights(last);
  const float b_out = *biases(last);
  const float scale = 2.0f / static_cast<float>(batch);
  float* delta = s.delta_a.data();
  float* delta_below = s.delta_b.data();
  vi index;
  for (int i = 0; i < kW; ++i) index[i] = i;
  dense<1, 4>(top, width(last), w_out, 1, 1, 1, delta, stride, [&](int, std::int64_t at, vf sum) {
    const vi limit = vi{} + static_cast<int>(std::min<std::int64_t>(batch - at, kW));
    return index < limit ? (sum + b_out - load(labels + at)) * scale : splat(0.0f);
  });
  // Backward, top layer first.
  float* g = s.gradient.data();
  for (int l = last; l >= 0; --l) {
    backward_layer<A>(input_of[static_cast<std::size_t>(l)], width(l), weights(l), width(l + 1), delta,
                      g + shape.weight_offset[static_cast<std::size_t>(l)], g + shape.bias_offset[static_cast<std::size_t>(l)],
                      l > 0 ? delta_below : nullptr, stride);
    std::swap(delta, delta_below);
  }
  if (gradient_out != nullptr) std::copy(g, g + shape.parameters, gradient_out);
  // Adam, as BatchedAdam computes it (and torch.optim.Adam).
  const float b1 = adam.beta1, b2 = adam.beta2, one_b1 = adam.one_minus_beta1, one_b2 = adam.one_minus_beta2;
  for (std::size_t q = 0; q < shape.parameters; ++q) {
    const float gq = g[q];
    const float m = b1 * first[q] + one_b1 * gq;
    const float v = b2 * second[q] + one_b2 * gq * gq;
    first[q] = m;
    second[q] = v;
    p[q] -= adam.step_size * m / (std::sqrt(v) / adam.root_correction2 + adam.eps);
  }
}

void step(const TrainShape& shape, float* p, float* first, float* second, const AdamStep& adam, const float* x, const float* labels,
          std::int64_t batch, std::int64_t stride, TrainScratch& s, float* gradient_out) {
  switch (shape.activation) {
    case Activation::Tanh: step_body<Act::Tanh>(shape, p, first, second, adam, x, labels, batch, stride, s, gradient_out); return;
    case Activation::Logistic: step_body<Act::Logistic>(shape, p, first, second, adam, x, labels, batch, stride, s, gradient_out); return;
    case Activation::Relu: step_body<Act::Relu>(shape, p, first, second, adam, x, labels, batch, stride, s, gradient_out); return;
  }
}
