#pragma once
// Summaries of a sample: mean, median and quartiles (linear interpolation between order
// statistics, numpy's default), for times to threshold.

#include <vector>

namespace game {

struct SampleSummary {
  long n = 0;
  double mean = 0, median = 0, q1 = 0, q3 = 0, min = 0, max = 0;
};

// The q-quantile of a sorted, non-empty sample (linear interpolation, numpy's default).
double quantile(const std::vector<double>& sorted, double q);

// An empty sample gives n = 0 and zeros.
SampleSummary summarize(std::vector<double> values);

// Spearman's rank correlation (midranks for ties); 0 when either side is constant.
double spearman(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace game
