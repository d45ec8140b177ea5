#include "stats/rank_sum.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include "util/errors.h"

namespace game {

namespace {

// P(U <= u) under H0 for sample sizes n1, n2 (no ties), by counting arrangements:
// f[i][j][k] = orderings of i a's and j b's with U = k; the largest value is either an a
// (beating all j b's: U grows by j) or a b. Rows of i are rolled, so memory is O(n2 n1 n2).
double exact_cdf(int n1, int n2, double u) {
  const auto width = static_cast<std::size_t>(n1) * static_cast<std::size_t>(n2) + 1;
  using Row = std::vector<std::vector<double>>;  // [j][k]
  Row previous(static_cast<std::size_t>(n2) + 1, std::vector<double>(width, 0.0));
  for (auto& cell : previous) cell[0] = 1;  // i = 0: one ordering, U = 0
  for (int i = 1; i <= n1; ++i) {
    Row current(static_cast<std::size_t>(n2) + 1, std::vector<double>(width, 0.0));
    current[0][0] = 1;
    for (int j = 1; j <= n2; ++j)
      for (std::size_t k = 0; k <= static_cast<std::size_t>(i * j); ++k)
        current[static_cast<std::size_t>(j)][k] =
            (k >= static_cast<std::size_t>(j) ? previous[static_cast<std::size_t>(j)][k - static_cast<std::size_t>(j)] : 0.0) +
            current[static_cast<std::size_t>(j) - 1][k];
    previous.swap(current);
  }
  const auto& counts = previous[static_cast<std::size_t>(n2)];
  const double total = std::accumulate(counts.begin(), counts.end(), 0.0);
  double below = 0;
  for (std::size_t k = 0; k < width && static_cast<double>(k) <= u; ++k) below += counts[k];
  return below / total;
}

}  // namespace

RankSumResult rank_sum_test(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.empty() || b.empty()) throw InputError("rank-sum: both samples need at least one value");
  for (double x : a)
    if (std::isnan(x)) throw InputError("rank-sum: sample a holds a NaN");
  for (double x : b)
    if (std::isnan(x)) throw InputError("rank-sum: sample b holds a NaN");
  const auto n1 = static_cast<double>(a.size()), n2 = static_cast<double>(b.size());

  // Midranks of the pooled sample, and the tie term sum(t^3 - t).
  std::vector<std::pair<double, int>> pooled;
  for (double x : a) pooled.push_back({x, 0});
  for (double x : b) pooled.push_back({x, 1});
  std::sort(pooled.begin(), pooled.end(), [](const auto& p, const auto& q) { return p.first < q.first; });
  double rank_sum_a = 0, tie_term = 0;
  bool ties = false;
  for (std::size_t i = 0; i < pooled.size();) {
    std::size_t j = i;
    while (j < pooled.size() && pooled[j].first == pooled[i].first) ++j;
    const double t = static_cast<double>(j - i);
    const double midrank = (static_cast<double>(i + 1) + static_cast<double>(j)) / 2.0;
    for (std::size_t k = i; k < j; ++k)
      if (pooled[k].second == 0) rank_sum_a += midrank;
    if (t > 1) {
      ties = true;
      tie_term += t * t * t - t;
    }
    i = j;
  }
  RankSumResult r;
  r.u = rank_sum_a - n1 * (n1 + 1) / 2;
  const double u_max = std::max(r.u, n1 * n2 - r.u);
  if ((a.size() <= 8 || b.size() <= 8) && !ties) {
    r.method = "exact";
    // Two-sided: 2 P(U >= u_max) = 2 (1 - P(U <= u_max - 1)), capped at 1 (scipy's rule).
    r.p = std::min(1.0, 2.0 * (1.0 - exact_cdf(static_cast<int>(n1), static_cast<int>(n2), u_max - 1)));
    return r;
  }
  r.method = "asymptotic";
  const double n = n1 + n2;
  const double mean = n1 * n2 / 2;
  const double sd = std::sqrt(n1 * n2 / 12.0 * ((n + 1) - tie_term / (n * (n - 1))));
  if (sd == 0) {
    r.p = 1.0;
    return r;
  }
  const double z = (u_max - mean - 0.5) / sd;
  r.p = std::min(1.0, std::erfc(z / std::sqrt(2.0)));  // 2 * (1 - Phi(z))
  return r;
}

}  // namespace game
