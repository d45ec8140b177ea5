#include "stats/bootstrap.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "stats/summary.h"
#include "util/errors.h"
#include "util/random.h"

namespace game {

CorrelationInterval spearman_bootstrap(const std::vector<double>& x, const std::vector<double>& y, int resamples, std::uint64_t seed, double level) {
  if (x.size() != y.size()) throw InputError(fmt::format("spearman bootstrap: {} x values but {} y values", x.size(), y.size()));
  if (x.size() < 3) throw InputError(fmt::format("spearman bootstrap: needs at least 3 pairs, got {}", x.size()));
  if (resamples < 1) throw InputError(fmt::format("spearman bootstrap: resamples must be >= 1, got {}", resamples));
  CorrelationInterval out;
  out.rho = spearman(x, y);
  out.resamples = resamples;
  Rng rng(seed);
  std::vector<double> rhos, bx(x.size()), by(y.size());
  rhos.reserve(static_cast<std::size_t>(resamples));
  for (int r = 0; r < resamples; ++r) {
    for (std::size_t i = 0; i < x.size(); ++i) {
      const std::size_t k = rng.below(x.size());
      bx[i] = x[k];
      by[i] = y[k];
    }
    rhos.push_back(spearman(bx, by));
  }
  std::sort(rhos.begin(), rhos.end());
  out.low = quantile(rhos, (1 - level) / 2);
  out.high = quantile(rhos, (1 + level) / 2);
  return out;
}

}  // namespace game
