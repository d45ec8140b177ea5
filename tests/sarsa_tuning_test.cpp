// The tuning stage on a toy score: it picks the grid's best setting, sees only tuning seeds
// (never a trial seed), and gives the same answer however its jobs are run.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <set>

#include "test_support.h"
#include "transfer/sarsa_tuning.h"
#include "util/errors.h"

namespace game {
namespace {

std::vector<std::uint64_t> trial_seeds(std::uint64_t seed, int trials) {
  std::vector<std::uint64_t> seeds;
  for (int t = 0; t < trials; ++t) seeds.push_back(seed + static_cast<std::uint64_t>(t));
  return seeds;
}

TEST(SarsaTuning, PicksTheBestSettingOfAToyGridAndUsesNoTrialSeed) {
  const SarsaSettings base{0.75, 0.99, 1.0, 0.01, 0.01};
  SarsaGrid grid;  // the paper's ranges: alpha {0.1, 0.2, 0.5, 0.75} x lambda {0.5, 0.9, 0.99}
  grid.seeds = 4;
  const std::vector<std::uint64_t> trials = trial_seeds(1, 30);
  const std::vector<std::uint64_t> seeds = tuning_seeds(1, grid.seeds, trials);
  ASSERT_EQ(seeds.size(), 4u);
  EXPECT_EQ(std::set<std::uint64_t>(seeds.begin(), seeds.end()).size(), 4u);
  std::mutex mutex;
  std::set<std::uint64_t> seen;
  // Lowest (best) at alpha 0.2, lambda 0.9; a seed-dependent offset shared by all settings.
  const SettingScore score = [&](const SarsaSettings& s, std::uint64_t seed) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      seen.insert(seed);
    }
    EXPECT_EQ(s.gamma, 1.0);
    EXPECT_EQ(s.epsilon, 0.01);
    return 200 + 1000 * std::abs(s.alpha - 0.2) + 500 * std::abs(s.lambda - 0.9) + static_cast<double>(seed % 7);
  };
  const TuningResult r = tune_sarsa(base, grid, seeds, score);
  ASSERT_EQ(r.points.size(), 12u);
  EXPECT_EQ(r.points[r.best].settings.alpha, 0.2);
  EXPECT_EQ(r.points[r.best].settings.lambda, 0.9);
  EXPECT_EQ(r.points[r.best].scores.size(), 4u);
  for (std::uint64_t s : seen) EXPECT_EQ(std::count(trials.begin(), trials.end(), s), 0) << s;
  EXPECT_EQ(seen, std::set<std::uint64_t>(seeds.begin(), seeds.end()));

  // Jobs run in another order (as threads would) give the same table.
  const TuningResult reversed = tune_sarsa(base, grid, seeds, score, [](std::size_t n, const std::function<void(std::size_t)>& job) {
    for (std::size_t i = n; i-- > 0;) job(i);
  });
  EXPECT_EQ(reversed.best, r.best);
  for (std::size_t p = 0; p < r.points.size(); ++p) EXPECT_EQ(reversed.points[p].scores, r.points[p].scores);
}

TEST(SarsaTuning, SkipsATrialSeedAndBreaksTiesByGridOrder) {
  const std::vector<std::uint64_t> first = tuning_seeds(5, 3, {});
  // Pretend the first tuning seed were a trial seed: it must be left out.
  const std::vector<std::uint64_t> avoided = tuning_seeds(5, 3, {first[0]});
  EXPECT_EQ(std::count(avoided.begin(), avoided.end(), first[0]), 0);
  EXPECT_EQ(avoided[0], first[1]);

  SarsaGrid grid;
  grid.alpha = {0.5, 0.1};
  grid.lambda = {0.9};
  grid.seeds = 1;
  const TuningResult r = tune_sarsa({}, grid, {7}, [](const SarsaSettings&, std::uint64_t) { return 3.0; });
  EXPECT_EQ(r.best, 0u);
  EXPECT_EQ(r.points[0].settings.alpha, 0.5);
}

TEST(SarsaTuning, RefusesAnEmptyOrOutOfRangeGrid) {
  SarsaGrid grid;
  grid.lambda = {};
  EXPECT_THROW(grid.validate("cfg.json", {}), InputError);
  grid = {};
  grid.alpha = {0.5, -1};
  const std::string refusal = testing::message_of<InputError>([&] { grid.validate("cfg.json", {}); });
  EXPECT_NE(refusal.find("cfg.json"), std::string::npos) << refusal;
  EXPECT_NE(refusal.find("alpha"), std::string::npos) << refusal;
  grid = {};
  grid.episodes = 0;
  EXPECT_THROW(grid.validate("cfg.json", {}), InputError);
}

}  // namespace
}  // namespace game
