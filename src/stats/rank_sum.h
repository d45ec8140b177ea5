#pragma once
// The two-sided Wilcoxon rank-sum (Mann-Whitney U) test, following scipy.stats.mannwhitneyu's
// defaults (method "auto"): the exact distribution of U when there are no ties and at least
// one sample has at most 8 values; otherwise the normal approximation with the tie correction of
// the variance and a continuity correction of 0.5. U is the statistic of the first sample.

#include <string>
#include <vector>

namespace game {

struct RankSumResult {
  double u = 0;        // U of sample a: the number of pairs (a_i, b_j) with a_i > b_j, ties counting 1/2
  double p = 1;        // two-sided p-value
  std::string method;  // "exact" or "asymptotic"
};

// Throws InputError when a sample is empty or holds a NaN.
RankSumResult rank_sum_test(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace game
