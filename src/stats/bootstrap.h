#pragma once
// A percentile bootstrap interval for Spearman's rho (summary.h): the pairs (x_i, y_i) are
// resampled with replacement `resamples` times from `seed`, rho taken of each resample, and
// the interval is the (1 - level) / 2 and (1 + level) / 2 quantiles of those rhos (linear
// interpolation, as numpy.percentile). A resample whose x or y is constant has rho 0
// (spearman()'s rule), and counts.

#include <cstdint>
#include <vector>

namespace game {

struct CorrelationInterval {
  double rho = 0;
  double low = 0, high = 0;
  int resamples = 0;
};

// Throws InputError when x and y differ in length, have fewer than 3 pairs, or resamples < 1.
CorrelationInterval spearman_bootstrap(const std::vector<double>& x, const std::vector<double>& y, int resamples, std::uint64_t seed,
                                       double level = 0.95);

}  // namespace game
