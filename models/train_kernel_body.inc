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

GAME_KERNEL_INLINE float horizontal_sum(vf v) {
  float total = 0;
  for (int i = 0; i < kW; ++i) total += v[i];
  return total;
}

// out[o][c] = act(b[o] + sum_i w[i][o] in[i][c]) for c < stride, two units at a time.
template <Act A>
GAME_KERNEL_INLINE void forward_layer(const float* in, int n_in, const float* w, const float* b, int n_out, float* out, std::int64_t stride) {
  for (int o = 0; o < n_out; ++o)
    for (std::int64_t c = 0; c < stride; c += kW) {
      vf acc = splat(b[o]);
      for (int i = 0; i < n_in; ++i) acc += w[static_cast<std::ptrdiff_t>(i) * n_out + o] * load(in + static_cast<std::ptrdiff_t>(i) * stride + c);
      store(out + static_cast<std::ptrdiff_t>(o) * stride + c, activate<A>(acc));
    }
}

// For a layer with inputs `in` [n_in][stride], weights w [n_in][n_out] and output deltas
// `delta` [n_out][stride]: its weight and bias gradients into g_w, g_b, and (if delta_in is
// given) the deltas of its inputs, delta_in[i][c] = act'(in[i][c]) sum_o w[i][o] delta[o][c].
template <Act A>
GAME_KERNEL_INLINE void backward_layer(const float* in, int n_in, const float* w, int n_out, const float* delta, float* g_w, float* g_b,
                                       float* delta_in, std::int64_t stride) {
  for (int o = 0; o < n_out; ++o) {
    const float* d = delta + static_cast<std::ptrdiff_t>(o) * stride;
    vf bias_sum = splat(0.0f);
    for (std::int64_t c = 0; c < stride; c += kW) bias_sum += load(d + c);
    g_b[o] = horizontal_sum(bias_sum);
    for (int i = 0; i < n_in; ++i) {
      const float* x = in + static_cast<std::ptrdiff_t>(i) * stride;
      vf sum = splat(0.0f);
      for (std::int64_t c = 0; c < stride; c += kW) sum += load(d + c) * load(x + c);
      g_w[static_cast<std::ptrdiff_t>(i) * n_out + o] = horizontal_sum(sum);
    }
  }
  if (delta_in == nullptr) return;
  for (int i = 0; i < n_in; ++i) {
    const float* wi = w + static_cast<std::ptrdiff_t>(i) * n_out;
    for (std::int64_t c = 0; c < stride; c += kW) {
      vf sum = splat(0.0f);
      for (int o = 0; o < n_out; ++o) sum += wi[o] * load(delta + static_cast<std::ptrdiff_t>(o) * stride + c);
      const std::ptrdiff_t at = static_cast<std::ptrdiff_t>(i) * stride + c;
      store(delta_in + at, sum * derivative_from_output<A>(load(in + at)));
    }
  }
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
  for (std::int64_t c = 0; c < stride; c += kW) {
    vf acc = splat(b_out);
    for (int i = 0; i < width(last); ++i) acc += w_out[i] * load(top + static_cast<std::ptrdiff_t>(i) * stride + c);
    const vi limit = vi{} + static_cast<int>(std::min<std::int64_t>(batch - c, kW));
    store(delta + c, index < limit ? (acc - load(labels + c)) * scale : splat(0.0f));
  }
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
