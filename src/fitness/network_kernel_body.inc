// The kernel's code, compiled once per instruction set by network_kernel.cpp through
// models/simd_compile.inc (each time in its own namespace, GAME_KERNEL_ISA saying which).
// Everything here is inlined into the two entry points at the end, errors() and activate().

#include "models/simd_math.inc"

// One layer over a tile: out[o][0 .. tile) = activation(b[o] + sum_k w[o][k] in[k][offset ..]),
// U output units at a time over NV * 16 columns, the accumulators in registers.
template <int NV, int U, Act A>
GAME_KERNEL_INLINE void dense(const float* const* in, std::int64_t offset, int n_in, const float* w, const float* b, int n_out, float* out,
                              std::int64_t tile) {
  int o = 0;
  for (; o + U <= n_out; o += U)
    for (std::int64_t c = 0; c < tile; c += kW * NV) {
      vf acc[U][NV];
      for (int u = 0; u < U; ++u)
        for (int v = 0; v < NV; ++v) acc[u][v] = splat(b[o + u]);
      for (int k = 0; k < n_in; ++k) {
        const float* x = in[k] + offset + c;
        vf xv[NV];
        for (int v = 0; v < NV; ++v) xv[v] = load(x + kW * v);
        for (int u = 0; u < U; ++u) {
          const float wk = w[static_cast<std::ptrdiff_t>(o + u) * n_in + k];
          for (int v = 0; v < NV; ++v) acc[u][v] += wk * xv[v];
        }
      }
      for (int u = 0; u < U; ++u)
        for (int v = 0; v < NV; ++v) store(out + static_cast<std::ptrdiff_t>(o + u) * tile + c + kW * v, activate<A>(acc[u][v]));
    }
  for (; o < n_out; ++o)
    for (std::int64_t c = 0; c < tile; c += kW * NV) {
      vf acc[NV];
      for (int v = 0; v < NV; ++v) acc[v] = splat(b[o]);
      for (int k = 0; k < n_in; ++k) {
        const float wk = w[static_cast<std::ptrdiff_t>(o) * n_in + k];
        const float* x = in[k] + offset + c;
        for (int v = 0; v < NV; ++v) acc[v] += wk * load(x + kW * v);
      }
      for (int v = 0; v < NV; ++v) store(out + static_cast<std::ptrdiff_t>(o) * tile + c + kW * v, activate<A>(acc[v]));
    }
}

template <int NV, int U>
GAME_KERNEL_INLINE void dense_activated(Activation activation, const float* const* in, std::int64_t offset, int n_in, const float* w,
                                        const float* b, int n_out, float* out, std::int64_t tile) {
  switch (activation) {
    case Activation::Tanh: dense<NV, U, Act::Tanh>(in, offset, n_in, w, b, n_out, out, tile); return;
    case Activation::Logistic: dense<NV, U, Act::Logistic>(in, offset, n_in, w, b, n_out, out, tile); return;
    case Activation::Relu: dense<NV, U, Act::Relu>(in, offset, n_in, w, b, n_out, out, tile); return;
  }
}

// The one-output last layer and its squared errors against the labels (columns from `valid`
// on masked), added to two lanes of eight doubles.
// (prediction - label)^2 of 16 columns from c0 (those from `valid` on masked) into two lanes.
GAME_KERNEL_INLINE void add_errors(vf prediction, const float* labels, std::int64_t c0, std::int64_t valid, vd* lanes) {
  vi index;
  for (int i = 0; i < kW; ++i) index[i] = i;
  const vi limit = vi{} + static_cast<int>(std::min<std::int64_t>(valid - c0, kW));
  const vf e = index < limit ? prediction - load(labels + c0) : splat(0.0f);
  const vd lo = low_half(e), hi = high_half(e);
  lanes[0] += lo * lo;
  lanes[1] += hi * hi;
}

// A network with one hidden layer, fused: each hidden unit is computed, activated and added to
// the output in registers, so no hidden value goes to memory; the same arithmetic, in the same
// order, as dense() followed by output_errors() (the same sums, bit for bit).
template <int NV, Act A>
GAME_KERNEL_INLINE void single_hidden_errors(const float* const* in, std::int64_t offset, int n_in, const float* w1, const float* b1, int h,
                                             const float* w2, float b2, const float* labels, std::int64_t valid, std::int64_t tile,
                                             vd* lanes) {
  for (std::int64_t c = 0; c < tile; c += kW * NV) {
    vf out[NV];
    for (int v = 0; v < NV; ++v) out[v] = splat(b2);
    for (int u = 0; u < h; ++u) {
      vf acc[NV];
      for (int v = 0; v < NV; ++v) acc[v] = splat(b1[u]);
      for (int k = 0; k < n_in; ++k) {
        const float wk = w1[static_cast<std::ptrdiff_t>(u) * n_in + k];
        const float* x = in[k] + offset + c;
        for (int v = 0; v < NV; ++v) acc[v] += wk * load(x + kW * v);
      }
      const float wu = w2[u];
      for (int v = 0; v < NV; ++v) out[v] += wu * activate<A>(acc[v]);
    }
    for (int v = 0; v < NV; ++v) add_errors(out[v], labels, c + kW * v, valid, lanes);
  }
}

template <int NV>
GAME_KERNEL_INLINE void single_hidden_activated(Activation activation, const float* const* in, std::int64_t offset, int n_in, const float* w1,
                                                const float* b1, int h, const float* w2, float b2, const float* labels, std::int64_t valid,
                                                std::int64_t tile, vd* lanes) {
  switch (activation) {
    case Activation::Tanh: single_hidden_errors<NV, Act::Tanh>(in, offset, n_in, w1, b1, h, w2, b2, labels, valid, tile, lanes); return;
    case Activation::Logistic: single_hidden_errors<NV, Act::Logistic>(in, offset, n_in, w1, b1, h, w2, b2, labels, valid, tile, lanes); return;
    case Activation::Relu: single_hidden_errors<NV, Act::Relu>(in, offset, n_in, w1, b1, h, w2, b2, labels, valid, tile, lanes); return;
  }
}

template <int NV>
GAME_KERNEL_INLINE void output_errors(const float* const* in, int n_in, const float* w, float bias, const float* labels, std::int64_t valid,
                                      std::int64_t tile, vd* lanes) {
  for (std::int64_t c = 0; c < tile; c += kW * NV) {
    vf acc[NV];
    for (int v = 0; v < NV; ++v) acc[v] = splat(bias);
    for (int k = 0; k < n_in; ++k) {
      const float wk = w[k];
      const float* x = in[k] + c;
      for (int v = 0; v < NV; ++v) acc[v] += wk * load(x + kW * v);
    }
    for (int v = 0; v < NV; ++v) add_errors(acc[v], labels, c + kW * v, valid, lanes);
  }
}

// The distinct source columns the networks read, ascending, into s.inputs; s.used[src] becomes
// the column's index there (-1 where unread). Returns their number.
GAME_KERNEL_INLINE int gather_source_columns(int m, const std::vector<int>& state, const float* states, std::int64_t stride, KernelScratch& s) {
  int sources = 0;
  for (int k = 0; k < m; ++k) sources = std::max(sources, state[static_cast<std::size_t>(k)] + 1);
  s.inputs.clear();
  std::vector<int>& used = s.used;
  used.assign(static_cast<std::size_t>(sources), -1);
  for (int k = 0; k < m; ++k) used[static_cast<std::size_t>(state[static_cast<std::size_t>(k)])] = 1;
  for (int src = 0; src < sources; ++src)
    if (used[static_cast<std::size_t>(src)] > 0) {
      used[static_cast<std::size_t>(src)] = static_cast<int>(s.inputs.size());
      s.inputs.push_back(states + static_cast<std::ptrdiff_t>(src) * stride);
    }
  return static_cast<int>(s.inputs.size());
}

// Folded first layers into s.folded: unit u of network j reads source column S[c] with the sum
// of its weights over the target variables k mapped to it (k ascending).
GAME_KERNEL_INLINE void fold_first_layers(const KernelNetwork* networks, int m, const std::vector<int>& state, int distinct, KernelScratch& s) {
  std::size_t folded = 0;
  for (int j = 0; j < m; ++j) folded += static_cast<std::size_t>(networks[j].widths[1]) * static_cast<std::size_t>(distinct);
  s.folded.assign(folded, 0.0f);
  float* f = s.folded.data();
  const std::vector<int>& used = s.used;
  for (int j = 0; j < m; ++j) {
    const KernelNetwork& net = networks[j];
    const int h = net.widths[1];
    for (int u = 0; u < h; ++u)
      for (int k = 0; k < m; ++k)
        f[u * distinct + used[static_cast<std::size_t>(state[static_cast<std::size_t>(k)])]] +=
            net.weights[static_cast<std::size_t>(u) * static_cast<std::size_t>(m) + static_cast<std::size_t>(k)];
    f += static_cast<std::ptrdiff_t>(h) * distinct;
  }
}

// Two tiles of hidden units, as wide as the widest hidden layer, and their row pointers.
GAME_KERNEL_INLINE void size_hidden_tiles(const KernelNetwork* networks, int m, KernelScratch& s) {
  int widest = 1;
  for (int j = 0; j < m; ++j)
    for (int l = 1; l < networks[j].layers(); ++l) widest = std::max(widest, networks[j].widths[static_cast<std::size_t>(l)]);
  const std::size_t hidden_size = static_cast<std::size_t>(widest) * static_cast<std::size_t>(kKernelTile);
  if (s.hidden_a.size() < hidden_size) s.hidden_a.resize(hidden_size);
  if (s.hidden_b.size() < hidden_size) s.hidden_b.resize(hidden_size);
  s.rows_a.resize(static_cast<std::size_t>(widest));
  s.rows_b.resize(static_cast<std::size_t>(widest));
  for (int u = 0; u < widest; ++u) {
    s.rows_a[static_cast<std::size_t>(u)] = s.hidden_a.data() + static_cast<std::ptrdiff_t>(u) * kKernelTile;
    s.rows_b[static_cast<std::size_t>(u)] = s.hidden_b.data() + static_cast<std::ptrdiff_t>(u) * kKernelTile;
  }
}

template <int NV, int U>
GAME_KERNEL_INLINE void errors_body(const KernelNetwork* networks, int m, const std::vector<int>& state, const float* states,
                                    const float* next_states, std::int64_t n, std::int64_t stride, double* sse, KernelScratch& s) {
  const int distinct = gather_source_columns(m, state, states, stride, s);
  fold_first_layers(networks, m, state, distinct, s);
  size_hidden_tiles(networks, m, s);
  vd lanes[64][2];  // up to 64 networks per call in one pass; more go in rounds
  for (int first = 0; first < m; first += 64) {
    const int count = std::min(64, m - first);
    for (int j = 0; j < count; ++j) lanes[j][0] = lanes[j][1] = vd{};
    for (std::int64_t t0 = 0; t0 < stride; t0 += kKernelTile) {
      const std::int64_t valid = std::min<std::int64_t>(kKernelTile, n - t0);
      const float* fj = s.folded.data();
      for (int j = 0; j < first; ++j) fj += static_cast<std::ptrdiff_t>(networks[j].widths[1]) * distinct;
      for (int jj = 0; jj < count; ++jj) {
        const int j = first + jj;
        const KernelNetwork& net = networks[j];
        const float* labels = next_states + static_cast<std::ptrdiff_t>(state[static_cast<std::size_t>(j)]) * stride + t0;
        // Fused when the first layer is short (Mountain Car's 2 source columns: 5% faster);
        // with many columns the paired units of dense() use the FMA ports better (Keepaway).
        // It keeps no hidden tile, so it takes kFusedTile rows a call, at every kFusedTile-th row;
        // its lanes still add its columns in ascending order.
        if (net.layers() == 2 && distinct <= 4) {
          if (t0 % kFusedTile == 0) {
            const std::int64_t span = std::min<std::int64_t>(kFusedTile, stride - t0);
            single_hidden_activated<NV>(net.activation, s.inputs.data(), t0, distinct, fj, net.biases.data(), net.widths[1],
                                        net.weights.data() + net.weight_offset[1], net.biases[net.bias_offset[1]], labels,
                                        std::min<std::int64_t>(span, n - t0), span, lanes[jj]);
          }
          fj += static_cast<std::ptrdiff_t>(net.widths[1]) * distinct;
          continue;
        }
        dense_activated<NV, U>(net.activation, s.inputs.data(), t0, distinct, fj, net.biases.data(), net.widths[1], s.hidden_a.data(), kKernelTile);
        fj += static_cast<std::ptrdiff_t>(net.widths[1]) * distinct;
        bool in_a = true;
        for (int l = 1; l + 1 < net.layers(); ++l) {
          dense_activated<NV, U>(net.activation, (in_a ? s.rows_a : s.rows_b).data(), 0, net.widths[static_cast<std::size_t>(l)],
                             net.weights.data() + net.weight_offset[static_cast<std::size_t>(l)],
                             net.biases.data() + net.bias_offset[static_cast<std::size_t>(l)], net.widths[static_cast<std::size_t>(l) + 1],
                             (in_a ? s.hidden_b : s.hidden_a).data(), kKernelTile);
          in_a = !in_a;
        }
        const int last = net.layers() - 1;
        output_errors<NV>((in_a ? s.rows_a : s.rows_b).data(), net.widths[static_cast<std::size_t>(last)],
                         net.weights.data() + net.weight_offset[static_cast<std::size_t>(last)],
                         net.biases[net.bias_offset[static_cast<std::size_t>(last)]],
                         labels, valid, kKernelTile, lanes[jj]);
      }
    }
    for (int jj = 0; jj < count; ++jj) {
      const vd both = lanes[jj][0] + lanes[jj][1];
      double total = 0;
      for (int i = 0; i < kW / 2; ++i) total += both[i];
      sse[first + jj] = total;
    }
  }
}

template <Act A>
GAME_KERNEL_INLINE void activate_all(float* x, std::int64_t n) {
  const std::int64_t whole = n / kW * kW;
  for (std::int64_t c = 0; c < whole; c += kW) store(x + c, activate<A>(load(x + c)));
  if (whole < n) {
    float rest[kW] = {};
    std::copy(x + whole, x + n, rest);
    store(rest, activate<A>(load(rest)));
    std::copy(rest, rest + (n - whole), x + whole);
  }
}

GAME_KERNEL_INLINE void activate_body(Activation activation, float* x, std::int64_t n) {
  switch (activation) {
    case Activation::Tanh: activate_all<Act::Tanh>(x, n); return;
    case Activation::Logistic: activate_all<Act::Logistic>(x, n); return;
    case Activation::Relu: activate_all<Act::Relu>(x, n); return;
  }
}


void errors(const KernelNetwork* networks, int m, const std::vector<int>& state, const float* states, const float* next_states,
            std::int64_t n, std::int64_t stride, double* sse, KernelScratch& s) {
  // kW * NV columns a chunk (64, 32, 16), U output units a pass: at most 8 accumulators on
  // AVX-512 and AVX2, 4 on SSE's 16 registers.
#if GAME_KERNEL_ISA == 512
  errors_body<4, 2>(networks, m, state, states, next_states, n, stride, sse, s);
#elif GAME_KERNEL_ISA == 256
  errors_body<4, 2>(networks, m, state, states, next_states, n, stride, sse, s);
#else
  errors_body<4, 1>(networks, m, state, states, next_states, n, stride, sse, s);
#endif
}

void activate(Activation activation, float* x, std::int64_t n) { activate_body(activation, x, n); }

void fma_peak(long iterations, double* flops) {
  // Twelve independent FMA chains, enough to hide their latency on two FMA pipes, named one by
  // one: in an array GCC keeps them in memory (a store-forward round trip per FMA), and the
  // empty asm makes each a register the compiler cannot see through (without it GCC 12 folded
  // the whole loop away, as the chains converge).
  vf c0 = splat(1.000f), c1 = splat(1.001f), c2 = splat(1.002f), c3 = splat(1.003f), c4 = splat(1.004f), c5 = splat(1.005f);
  vf c6 = splat(1.006f), c7 = splat(1.007f), c8 = splat(1.008f), c9 = splat(1.009f), c10 = splat(1.010f), c11 = splat(1.011f);
  const vf a = splat(0.9999999f), b = splat(1e-7f);
  for (long k = 0; k < iterations; ++k) {
    c0 = c0 * a + b, c1 = c1 * a + b, c2 = c2 * a + b, c3 = c3 * a + b, c4 = c4 * a + b, c5 = c5 * a + b;
    c6 = c6 * a + b, c7 = c7 * a + b, c8 = c8 * a + b, c9 = c9 * a + b, c10 = c10 * a + b, c11 = c11 * a + b;
    asm volatile("" : "+v"(c0), "+v"(c1), "+v"(c2), "+v"(c3), "+v"(c4), "+v"(c5), "+v"(c6), "+v"(c7), "+v"(c8), "+v"(c9), "+v"(c10), "+v"(c11));
  }
  float lanes[kW];
  store(lanes, ((c0 + c1) + (c2 + c3)) + ((c4 + c5) + (c6 + c7)) + ((c8 + c9) + (c10 + c11)));
  volatile float sink = lanes[0];  // the loop's result is used
  (void)sink;
  *flops = 2.0 * kW * 12 * static_cast<double>(iterations);
}
