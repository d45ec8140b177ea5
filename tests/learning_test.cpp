// Learning reaches the levels the literature reports: the RL substrate works end to end.

#include <gtest/gtest.h>

#include "envs/registry.h"
#include "rl/episode_runner.h"
#include "rl/learning_curve.h"
#include "rl/learning_defaults.h"
#include "test_support.h"

namespace game {
namespace {

std::vector<EpisodeResult> train(const std::string& env_name, int episodes, std::uint64_t seed) {
  auto env = make_environment(env_name);
  const auto agent = testing::agent_from_defaults(env->spec(), derive_seed(seed, kAgentStream));
  return train_agent(*env, *agent, episodes, seed);
}

TEST(Learning, Mc2dReachesUnder200StepsWithin100Episodes) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const auto episodes = train("mc2d", 100, seed);
    const double last10 = mean_steps(episodes, 100, 10);
    // Measured over seeds 1-12: the last 10 of 100 episodes average 98.5-146.9 steps, the
    // first episode takes 528-2985; every seed must be under 200, and well below its start.
    EXPECT_LT(last10, 200) << "seed " << seed;
    EXPECT_GT(episodes[0].steps, 2 * last10) << "seed " << seed;
  }
}

TEST(Learning, Mc3dPaperSettingsReachTheThreshold) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const auto episodes = train("mc3d", 150, seed);
    // Measured over seeds 1-10: the mean of 10 episodes first reaches 1000 steps after 38-63
    // episodes; every seed must within 120.
    const auto reached = episodes_to_threshold(episodes, 1000);
    ASSERT_TRUE(reached.has_value()) << "seed " << seed;
    EXPECT_LE(*reached, 120) << "seed " << seed;
  }
}

TEST(Learning, SameSeedSameCurve) {
  const auto a = train("mc2d", 20, 7), b = train("mc2d", 20, 7), c = train("mc2d", 20, 8);
  std::vector<int> sa, sb, sc;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sa.push_back(a[i].steps);
    sb.push_back(b[i].steps);
    sc.push_back(c[i].steps);
  }
  EXPECT_EQ(sa, sb);
  EXPECT_NE(sa, sc);
}

TEST(LearningCurve, ThresholdAndMeans) {
  std::vector<EpisodeResult> e;
  for (int s : {5000, 3000, 1200, 900, 800}) e.push_back({s, -double(s), true});
  EXPECT_EQ(episodes_to_threshold(e, 1000, 2), std::optional<int>(5));  // (1200 + 900) / 2 > 1000, (900 + 800) / 2 ok
  EXPECT_EQ(episodes_to_threshold(e, 1000, 10), std::nullopt);
  EXPECT_EQ(episodes_to_threshold(e, 100, 1), std::nullopt);
  EXPECT_DOUBLE_EQ(mean_steps(e, 5, 2), 850);
  EXPECT_DOUBLE_EQ(mean_steps(e, 2, 10), 4000);
}

}  // namespace
}  // namespace game
