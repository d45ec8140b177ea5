// The statistics against independent references, in one /usr/bin/python3 call for all of
// them: the rank-sum test against scipy.stats.mannwhitneyu (Debian's python3-scipy), the
// quartiles of summarize() against numpy.percentile, and spearman() against
// scipy.stats.spearmanr.

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "stats/rank_sum.h"
#include "stats/summary.h"
#include "test_support.h"
#include "util/atomic_file.h"
#include "util/child_process.h"
#include "util/errors.h"

namespace game {
namespace {

using Sample = std::vector<double>;

struct Case {
  Sample a, b;
};

// Ascending runs with no ties: n values starting at `start`, step `step`.
Sample run(int n, double start, double step) {
  Sample s;
  for (int i = 0; i < n; ++i) s.push_back(start + step * i);
  return s;
}

const std::vector<Case> kRankSumCases{
    {{1, 2, 3}, {4, 5, 6}},                                                                               // exact, extreme
    {{1.5, 2.5, 9, 4}, {3, 7, 8, 10, 11}},                                                                // exact
    {{1, 2, 2, 3}, {2, 3, 4, 5}},                                                                         // ties: asymptotic
    {{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}, {3.5, 4.5, 5.5, 6.5, 7.5, 8.5, 9.5, 10.5, 11.5, 12.5, 13.5, 14.5}},  // large: asymptotic
    {{5, 5, 5}, {5, 5, 5}},                                                                               // all tied
    {{3.1, 1.2, 8.4, 5.5, 2.2, 7.7, 6.1, 4.4, 9.9}, {1.1, 2.1, 3.3, 0.5, 6.6, 2.9, 4.1}},
    {{120, 340, 95, 410, 88, 230, 150, 175, 260, 300, 99, 143, 512, 77, 201},
     {600, 720, 480, 1000, 1000, 530, 610, 700, 650, 990, 1000, 870, 455, 560, 720}},  // ties at a cap
    // The exact / asymptotic boundary (scipy's "auto": exact when a sample has at most 8 values
    // and nothing ties). Interleaved runs, so the p-values are moderate and the two methods differ.
    {run(8, 0.25, 1.0), run(12, 0.0, 0.9)},  // 8 vs 12: exact
    {run(12, 0.0, 0.9), run(8, 0.25, 1.0)},  // 12 vs 8: exact
    {run(9, 0.25, 1.0), run(9, 0.0, 1.1)},   // 9 vs 9: asymptotic
    {run(9, 0.25, 1.0), run(12, 0.0, 0.9)},  // 9 vs 12: asymptotic
    {run(8, 0.25, 1.0), run(8, 0.0, 1.1)},   // 8 vs 8: exact
};
const std::vector<std::string> kBoundaryMethods{"exact", "exact", "asymptotic", "asymptotic", "exact"};

const std::vector<Sample> kSummaryCases{
    {7},
    {3, 1},
    {4, 1, 3, 2},
    {10, 20, 30, 40, 50},
    {5, 5, 1, 9, 2, 8, 8, 3},
    {120, 340, 95, 410, 88, 230, 150, 175, 260, 300, 99, 143, 512, 77, 201},
    {0.1, -2.5, 3.25, 1e3, 7.5, 7.5, -0.001},
};

const std::vector<Case> kSpearmanCases{
    {{1, 2, 3, 4, 5}, {5, 6, 7, 8, 7}},
    {{1, 2, 3, 4, 5}, {5, 4, 3, 2, 1}},
    {{1, 1, 2, 2, 3, 4}, {10, 9, 9, 7, 1, 2}},  // ties on both sides: midranks
    {{3.5, 1.2, 8.8, 4.4, 0.1, 9.9, 2.2}, {1, 2, 3, 4, 5, 6, 7}},
    {{120, 340, 95, 410, 88, 230, 150, 175}, {600, 720, 480, 1000, 1000, 530, 610, 700}},
};

// Every reference value from one Python process, or nothing when /usr/bin/python3 lacks
// scipy or numpy.
std::optional<nlohmann::json> references() {
  static const std::optional<nlohmann::json> cached = []() -> std::optional<nlohmann::json> {
    testing::ScratchDir dir;
    nlohmann::json in = {{"ranksum", nlohmann::json::array()}, {"summary", kSummaryCases}, {"spearman", nlohmann::json::array()}};
    for (const auto& c : kRankSumCases) in["ranksum"].push_back({c.a, c.b});
    for (const auto& c : kSpearmanCases) in["spearman"].push_back({c.a, c.b});
    write_file_atomically(dir.file("in.json"), in.dump());
    const std::string script = R"(
import json, sys
import numpy as np
from scipy.stats import mannwhitneyu, spearmanr
cases = json.load(open(sys.argv[1]))
out = {"ranksum": [], "summary": [], "spearman": []}
for a, b in cases["ranksum"]:
    r = mannwhitneyu(a, b)
    out["ranksum"].append([float(r.statistic), float(r.pvalue)])
for x in cases["summary"]:
    out["summary"].append([float(np.mean(x)), float(np.median(x)), float(np.percentile(x, 25)), float(np.percentile(x, 75)), float(np.min(x)), float(np.max(x))])
for x, y in cases["spearman"]:
    out["spearman"].append(float(spearmanr(x, y)[0]))
json.dump(out, open(sys.argv[2], "w"))
)";
    write_file_atomically(dir.file("ref.py"), script);
    if (run_child({"/usr/bin/python3", dir.file("ref.py"), dir.file("in.json"), dir.file("out.json")}, {{}, "", "/dev/null"}).status != 0) return std::nullopt;
    return nlohmann::json::parse(read_file(dir.file("out.json")));
  }();
  return cached;
}

#define REQUIRE_REFERENCES(ref)  \
  const auto ref = references(); \
  if (!ref) GTEST_SKIP() << "/usr/bin/python3 has no scipy/numpy (apt-get install python3-scipy): cannot compare"

std::string show(const Case& c) { return fmt::format("a=[{}] b=[{}]", fmt::join(c.a, ","), fmt::join(c.b, ",")); }

TEST(RankSum, ExactUpToEightValuesInASampleWithoutTies) {
  const std::size_t first = kRankSumCases.size() - kBoundaryMethods.size();
  for (std::size_t i = 0; i < kBoundaryMethods.size(); ++i) {
    const auto& c = kRankSumCases[first + i];
    EXPECT_EQ(rank_sum_test(c.a, c.b).method, kBoundaryMethods[i]) << c.a.size() << " vs " << c.b.size();
  }
  // The exact and the normal approximation's p-values of these cases differ by far more than
  // the reference comparison's 1e-12, so a boundary moved either way fails there too.
}

TEST(RankSum, KnownValuesAndMethods) {
  const RankSumResult r = rank_sum_test({1, 2, 3}, {4, 5, 6});
  EXPECT_EQ(r.method, "exact");
  EXPECT_DOUBLE_EQ(r.u, 0);
  EXPECT_NEAR(r.p, 0.1, 1e-12);  // 2 / C(6, 3)
  EXPECT_EQ(rank_sum_test({1, 2, 2, 3}, {2, 3, 4, 5}).method, "asymptotic");
  EXPECT_DOUBLE_EQ(rank_sum_test({5, 5}, {5, 5}).p, 1.0);
  EXPECT_THROW(rank_sum_test({}, {1}), InputError);
  EXPECT_THROW(rank_sum_test({std::nan("")}, {1}), InputError);
}

// One test, so one Python process for every comparison (ctest runs each test on its own).
TEST(StatsReference, RankSumQuartilesAndSpearmanAgreeWithScipyAndNumpy) {
  REQUIRE_REFERENCES(ref);
  // mannwhitneyu: U and the two-sided p.
  for (std::size_t i = 0; i < kRankSumCases.size(); ++i) {
    const auto& c = kRankSumCases[i];
    const RankSumResult r = rank_sum_test(c.a, c.b);
    EXPECT_DOUBLE_EQ(r.u, (*ref)["ranksum"][i][0].get<double>()) << show(c);
    EXPECT_NEAR(r.p, (*ref)["ranksum"][i][1].get<double>(), 1e-12) << show(c) << " (" << r.method << ")";
  }
  // numpy.percentile (linear interpolation) and the mean, median, min and max.
  for (std::size_t i = 0; i < kSummaryCases.size(); ++i) {
    const SampleSummary s = summarize(kSummaryCases[i]);
    const auto& want = (*ref)["summary"][i];
    const std::string name = fmt::format("[{}]", fmt::join(kSummaryCases[i], ","));
    EXPECT_EQ(s.n, static_cast<long>(kSummaryCases[i].size())) << name;
    EXPECT_NEAR(s.mean, want[0].get<double>(), 1e-9) << name;
    EXPECT_NEAR(s.median, want[1].get<double>(), 1e-12) << name;
    EXPECT_NEAR(s.q1, want[2].get<double>(), 1e-12) << name;
    EXPECT_NEAR(s.q3, want[3].get<double>(), 1e-12) << name;
    EXPECT_EQ(s.min, want[4].get<double>()) << name;
    EXPECT_EQ(s.max, want[5].get<double>()) << name;
  }
  EXPECT_EQ(summarize({}).n, 0);
  // scipy.stats.spearmanr, midranks for ties.
  for (std::size_t i = 0; i < kSpearmanCases.size(); ++i)
    EXPECT_NEAR(spearman(kSpearmanCases[i].a, kSpearmanCases[i].b), (*ref)["spearman"][i].get<double>(), 1e-12) << show(kSpearmanCases[i]);
  EXPECT_EQ(spearman({1, 1, 1}, {1, 2, 3}), 0.0);  // a constant side (scipy: NaN)
}

}  // namespace
}  // namespace game
