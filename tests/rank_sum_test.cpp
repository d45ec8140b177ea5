// The rank-sum test against scipy.stats.mannwhitneyu (Debian's python3-scipy).

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "stats/rank_sum.h"
#include "util/errors.h"

namespace game {
namespace {

struct Case {
  std::vector<double> a, b;
};

const std::vector<Case> kCases{
    {{1, 2, 3}, {4, 5, 6}},                                                            // exact, extreme
    {{1.5, 2.5, 9, 4}, {3, 7, 8, 10, 11}},                                             // exact
    {{1, 2, 2, 3}, {2, 3, 4, 5}},                                                      // ties: asymptotic
    {{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}, {3.5, 4.5, 5.5, 6.5, 7.5, 8.5, 9.5, 10.5, 11.5, 12.5, 13.5, 14.5}},  // large: asymptotic
    {{5, 5, 5}, {5, 5, 5}},                                                            // all tied
    {{3.1, 1.2, 8.4, 5.5, 2.2, 7.7, 6.1, 4.4, 9.9}, {1.1, 2.1, 3.3, 0.5, 6.6, 2.9, 4.1}},
    {{120, 340, 95, 410, 88, 230, 150, 175, 260, 300, 99, 143, 512, 77, 201},
     {600, 720, 480, 1000, 1000, 530, 610, 700, 650, 990, 1000, 870, 455, 560, 720}},  // ties at a cap
};

// U and p from scipy, or nothing when /usr/bin/python3 lacks scipy.
bool scipy_result(const Case& c, double& u, double& p) {
  const std::string command = fmt::format(
      "/usr/bin/python3 -c 'from scipy.stats import mannwhitneyu as m; r = m([{}], [{}]); print(repr(float(r.statistic)), repr(float(r.pvalue)))' 2>/dev/null",
      fmt::join(c.a, ","), fmt::join(c.b, ","));
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return false;
  const int read = std::fscanf(pipe, "%lf %lf", &u, &p);
  return ::pclose(pipe) == 0 && read == 2;
}

TEST(RankSum, AgreesWithScipy) {
  double u = 0, p = 0;
  if (!scipy_result(kCases[0], u, p)) GTEST_SKIP() << "/usr/bin/python3 has no scipy (apt-get install python3-scipy): cannot compare";
  for (const auto& c : kCases) {
    ASSERT_TRUE(scipy_result(c, u, p));
    const RankSumResult r = rank_sum_test(c.a, c.b);
    EXPECT_DOUBLE_EQ(r.u, u) << fmt::format("a=[{}] b=[{}]", fmt::join(c.a, ","), fmt::join(c.b, ","));
    EXPECT_NEAR(r.p, p, 1e-12) << fmt::format("a=[{}] b=[{}] ({})", fmt::join(c.a, ","), fmt::join(c.b, ","), r.method);
  }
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

}  // namespace
}  // namespace game
