#include "experiments/bench/activation_ulps.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "fitness/network_kernel.h"
#include "util/float_ulps.h"

namespace game::bench {
namespace {

void record(double error, double x, double& worst, double& at) {
  if (error > worst) {
    worst = error;
    at = x;
  }
}

}  // namespace

ActivationErrors measure_activation_errors(float limit) {
  ActivationErrors e;
  constexpr std::size_t kChunk = 1 << 20;
  std::vector<float> x, t(kChunk), l(kChunk);
  x.reserve(kChunk);
  // Every bit pattern, in chunks: the positive floats up to limit, then their negatives.
  std::uint32_t limit_bits;
  std::memcpy(&limit_bits, &limit, sizeof(limit_bits));
  for (std::uint32_t sign : {0u, 0x80000000u}) {
    for (std::uint64_t start = 0; start <= limit_bits; start += kChunk) {
      x.clear();
      for (std::uint64_t b = start; b < start + kChunk && b <= limit_bits; ++b) {
        const std::uint32_t bits = static_cast<std::uint32_t>(b) | sign;
        float f;
        std::memcpy(&f, &bits, sizeof(f));
        x.push_back(f);
      }
      const auto n = static_cast<std::int64_t>(x.size());
      std::copy(x.begin(), x.end(), t.begin());
      std::copy(x.begin(), x.end(), l.begin());
      kernel_activate(Activation::Tanh, t.data(), n);
      kernel_activate(Activation::Logistic, l.data(), n);
      for (std::int64_t i = 0; i < n; ++i) {
        const double v = x[i], tanh = std::tanh(v), logistic = 1 / (1 + std::exp(-v));
        record(ulps_between(t[i], static_cast<float>(tanh)), v, e.tanh_ulps, e.tanh_at);
        if (logistic >= 0.25) record(ulps_between(l[i], static_cast<float>(logistic)), v, e.logistic_ulps, e.logistic_at);
        e.tanh_abs = std::fmax(e.tanh_abs, std::fabs(t[i] - tanh));
        e.logistic_abs = std::fmax(e.logistic_abs, std::fabs(l[i] - logistic));
      }
      e.floats += static_cast<double>(n);
    }
  }
  return e;
}

}  // namespace game::bench
