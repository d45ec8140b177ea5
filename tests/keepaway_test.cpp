// Keepaway on Box2D: the state variables, the referee, the skills, the SMDP and its policies,
// and learning keepers.

#include <gtest/gtest.h>

#include <cmath>

#include "envs/keepaway/keeper_policy.h"
#include "envs/keepaway/keepaway_config.h"
#include "envs/keepaway/referee.h"
#include "envs/keepaway/skills.h"
#include "envs/keepaway/state_features.h"
#include "envs/registry.h"
#include "rl/agent_file.h"
#include "rl/learning_defaults.h"
#include "rl/sarsa_keepers.h"
#include "test_support.h"
#include "util/errors.h"

namespace game::keepaway {
namespace {

KeepawayConfig quiet(const std::string& name) {
  KeepawayConfig config = parse_keepaway_name(name);
  config.noise = false;
  return config;
}

double mean_seconds(KeepawaySmdp& task, KeeperPolicy& policy, int episodes, std::uint64_t seed) {
  double total = 0.0;
  for (int e = 0; e < episodes; ++e) total += run_keepaway_episode(task, policy, derive_seed(seed, 1, static_cast<std::uint64_t>(e))).seconds;
  return total / episodes;
}

TEST(KeepawayConfig, ParsesNamesAndRefusesBadSizes) {
  const auto c = parse_keepaway_name("keepaway-4v3");
  EXPECT_EQ(c.keepers, 4);
  EXPECT_EQ(c.takers, 3);
  EXPECT_EQ(c.field_size, 25.0);
  EXPECT_EQ(parse_keepaway_name("keepaway-3v2-20x20").field_size, 20.0);
  EXPECT_EQ(parse_keepaway_name("keepaway-3v2-20x20").name(), "keepaway-3v2-20x20");
  for (const char* name : {"keepaway-7v6", "keepaway-5v4", "keepaway-6v2"}) EXPECT_NO_THROW(parse_keepaway_name(name)) << name;
  for (const char* bad : {"keepaway-3v3", "keepaway-2v3", "keepaway-3v1", "keepaway-8v7", "keepaway-3v2-5x5", "keepaway-3v2-80x80",
                          "keepaway-3v2-20x25", "keepaway-x", "keepaway-3v2-20"})
    EXPECT_THROW(parse_keepaway_name(bad), InputError) << bad;
  EXPECT_EQ(task_spec("keepaway-4v3").num_state_variables(), 19);  // 4N + 2M - 3
  EXPECT_THROW(make_environment("keepaway-3v2"), InputError);       // an SMDP, not a step() task
}

TEST(KeepawayState, VariablesOnConstructedPositions) {
  KeepawaySmdp task(quiet("keepaway-3v2"));
  // K1 (id 0) has the ball; id 2 is 6 m away, id 1 is 10 m away; taker id 4 is 3 m away, id 3 5 m.
  task.reset_to({{10, 10}, {20, 10}, {10, 16}, {13, 14}, {10, 7}}, {10.5, 10}, 1);
  ASSERT_EQ(task.decider(), 0);
  EXPECT_EQ(task.cycle(), 0);
  EXPECT_EQ(task.teammates(), (std::vector<int>{2, 1}));
  const std::vector<double> expected = {
      std::hypot(2.5, 2.5),                                    // dist(K1,C)
      6.0, 10.0,                                               // dist(K1,K2), dist(K1,K3)
      3.0, 5.0,                                                // dist(K1,T1), dist(K1,T2)
      std::hypot(2.5, 3.5), std::hypot(7.5, 2.5),              // dist(K2,C), dist(K3,C)
      std::hypot(2.5, 5.5), std::hypot(0.5, 1.5),              // dist(T1,C), dist(T2,C)
      std::hypot(3.0, 2.0), std::hypot(7.0, 4.0),              // min_dist(K2,T), min_dist(K3,T)
      std::acos(0.8) * 180 / M_PI, std::acos(0.6) * 180 / M_PI  // min_ang(K2,K1,T), min_ang(K3,K1,T)
  };
  ASSERT_EQ(task.state().size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_NEAR(task.state()[i], expected[i], 1e-5) << task.spec().state_variables[i].name;  // Box2D keeps float positions
  EXPECT_EQ(task.spec().state_variables[11].name, "min_ang(K2,K1,T)");
  EXPECT_EQ(task.spec().actions, (std::vector<std::string>{"Hold", "Pass2", "Pass3"}));
}

TEST(KeepawayReferee, BallOutOfTheFieldEndsTheEpisode) {
  KeepawayWorld world(quiet("keepaway-3v2"));
  Referee referee;
  world.place({{5, 5}, {20, 5}, {5, 20}, {20, 20}, {21, 20}}, {12, 12});
  EXPECT_EQ(referee.judge(world), EpisodeEnd::None);
  world.place({{5, 5}, {20, 5}, {5, 20}, {20, 20}, {21, 20}}, {25.2, 12});
  EXPECT_EQ(referee.judge(world), EpisodeEnd::BallOut);
  world.place({{5, 5}, {20, 5}, {5, 20}, {20, 20}, {21, 20}}, {12, -0.1});
  EXPECT_EQ(referee.judge(world), EpisodeEnd::BallOut);
}

TEST(KeepawayReferee, TakersInRangeForFourCyclesTakeTheBall) {
  KeepawayWorld world(quiet("keepaway-3v2"));
  Rng rng(1);
  Referee referee;
  world.place({{5, 5}, {20, 5}, {5, 20}, {12.8, 12}, {20, 20}}, {12, 12});  // taker 0.8 m from the ball
  for (int cycle = 1; cycle <= kTakerPossessionCycles; ++cycle) {
    world.step(rng);
    EXPECT_EQ(referee.judge(world), EpisodeEnd::None) << cycle;
    EXPECT_EQ(referee.taker_cycles(), cycle);
  }
  // As the server's referee: the count is judged at the start of the next cycle's analysis.
  world.step(rng);
  EXPECT_EQ(referee.judge(world), EpisodeEnd::Taken);
}

TEST(KeepawayReferee, OnlyAKeeperAloneAtTheBallResetsTheCount) {
  KeepawayWorld world(quiet("keepaway-3v2"));
  Referee referee;
  world.place({{5, 5}, {20, 5}, {5, 20}, {12.8, 12}, {20, 20}}, {12, 12});
  referee.judge(world);
  referee.judge(world);
  world.place({{5, 5}, {20, 5}, {5, 20}, {2, 2}, {20, 20}}, {12, 12});  // nobody in range: the count stays
  referee.judge(world);
  EXPECT_EQ(referee.taker_cycles(), 2);
  world.place({{11.2, 12}, {20, 5}, {5, 20}, {12.8, 12}, {20, 20}}, {12, 12});  // keeper and taker: it goes on
  referee.judge(world);
  EXPECT_EQ(referee.taker_cycles(), 3);
  world.place({{11.2, 12}, {20, 5}, {5, 20}, {2, 2}, {20, 20}}, {12, 12});  // keeper alone: reset
  referee.judge(world);
  EXPECT_EQ(referee.taker_cycles(), 0);
}

TEST(KeepawaySmdp, SameSeedSameEpisodesOtherSeedOthers) {
  KeepawaySmdp a(parse_keepaway_name("keepaway-3v2")), b(parse_keepaway_name("keepaway-3v2"));
  HandCodedKeeper pa(a.layout()), pb(b.layout());
  std::vector<long> first, second, other;
  for (int e = 0; e < 20; ++e) {
    first.push_back(run_keepaway_episode(a, pa, 100 + e).cycles);
    second.push_back(run_keepaway_episode(b, pb, 100 + e).cycles);
    other.push_back(run_keepaway_episode(b, pb, 500 + e).cycles);
  }
  EXPECT_EQ(first, second);
  EXPECT_NE(first, other);
}

TEST(KeepawaySmdp, DecisionsComeOnlyWithTheBallKickable) {
  KeepawaySmdp task(parse_keepaway_name("keepaway-4v3"));
  RandomKeeper policy(task.spec().num_actions(), 3);
  for (int e = 0; e < 10; ++e) {
    task.reset(static_cast<std::uint64_t>(e));
    while (!task.done()) {
      ASSERT_TRUE(task.world().ball_kickable_by(task.decider()));
      ASSERT_EQ(task.state().size(), 19u);
      task.act(policy.choose(task.decider(), task.state(), task.cycle()));
    }
    EXPECT_NE(task.end(), EpisodeEnd::None);
  }
  EXPECT_THROW(task.act(0), InputError);
}

TEST(KeepawaySmdp, TheTimeLimitCutsEpisodesOff) {
  KeepawayConfig config = parse_keepaway_name("keepaway-3v2");
  config.max_episode_seconds = 1.0;
  KeepawaySmdp task(config);
  HandCodedKeeper policy(task.layout());
  int cut = 0;
  for (int e = 0; e < 20; ++e) {
    const auto r = run_keepaway_episode(task, policy, static_cast<std::uint64_t>(e));
    EXPECT_LE(r.cycles, 10);
    cut += r.end == EpisodeEnd::TimeLimit;
  }
  EXPECT_GT(cut, 10);  // hand-coded keepers mostly keep the ball for a second
}

TEST(KeepawayPolicies, HandCodedKeepsTheBallLongerThanRandomAndRandomThanHold) {
  for (const char* name : {"keepaway-3v2", "keepaway-3v2-20x20", "keepaway-4v3"}) {
    KeepawaySmdp task(parse_keepaway_name(name));
    auto random = make_fixed_policy("random", task, 1);
    auto hold = make_fixed_policy("hold", task, 1);
    auto handcoded = make_fixed_policy("handcoded", task, 1);
    const double r = mean_seconds(task, *random, 200, 7), h = mean_seconds(task, *hold, 200, 7), c = mean_seconds(task, *handcoded, 200, 7);
    // Measured (1000 episodes, seed 1): hand-coded over random 2.5x in 3v2 on 20 x 20 m, 2.9x
    // on 25 x 25 m, 1.55x in 4v3, where the third taker marks a keeper.
    EXPECT_GT(c, (std::string(name) == "keepaway-4v3" ? 1.25 : 1.8) * r) << name;
    EXPECT_GT(c, h) << name;
    EXPECT_GT(r, h) << name;
  }
  KeepawaySmdp task(parse_keepaway_name("keepaway-3v2"));
  EXPECT_THROW(make_fixed_policy("greedy", task, 1), InputError);
}

TEST(KeepawayLearning, SarsaKeepersBeatRandomWithinSixSimulatedHours) {
  KeepawaySmdp task(parse_keepaway_name("keepaway-3v2"));
  const auto d = learning_defaults(task.spec());
  EXPECT_EQ(d.tile_coding.tilings, 32);
  EXPECT_EQ(d.tile_coding.tiles.front(), 9);  // 17.7 m / 2 m, the framework's width for dist(K1,C)
  EXPECT_EQ(d.tile_coding.tiles.back(), 18);  // 180 degrees / 10
  SarsaKeepers keepers(task.spec(), 3, d.tile_coding, d.sarsa, /*shared=*/false, 5);
  double simulated = 0;
  for (std::uint64_t e = 0; simulated < 6 * 3600; ++e) simulated += run_keepaway_episode(task, keepers, derive_seed(9, 1, e)).seconds;
  keepers.set_learning(false);
  keepers.set_epsilon(0.0);
  RandomKeeper random(task.spec().num_actions(), 5);
  const double learned = mean_seconds(task, keepers, 300, 77), baseline = mean_seconds(task, random, 300, 77);
  // Measured: 1.78-2.09x random over seeds 1-10 (game agent train --env keepaway-3v2 --hours 6
  // --independent, then 300 greedy episodes); 1.5x is well inside that.
  EXPECT_GT(learned, 1.5 * baseline) << "learned " << learned << " s, random " << baseline << " s";
}

TEST(KeepawayLearning, SharedKeepersUpdateOneSetOfWeights) {
  KeepawaySmdp task(parse_keepaway_name("keepaway-3v2"));
  const auto d = learning_defaults(task.spec());
  SarsaKeepers keepers(task.spec(), 3, d.tile_coding, d.sarsa, /*shared=*/true, 5);
  for (std::uint64_t e = 0; e < 20; ++e) run_keepaway_episode(task, keepers, e);
  EXPECT_EQ(&keepers.agent(0).weights(), &keepers.agent(2).weights());
  EXPECT_EQ(keepers.weight_sets().size(), 1u);
  bool learned = false;
  for (double w : keepers.agent(1).weights()) learned |= w != 0;
  EXPECT_TRUE(learned);
}

TEST(KeepawayLearning, AgentFileKeepsEveryKeepersWeights) {
  game::testing::ScratchDir dir;
  KeepawaySmdp task(parse_keepaway_name("keepaway-3v2"));
  const auto d = learning_defaults(task.spec());
  SarsaKeepers keepers(task.spec(), 3, d.tile_coding, d.sarsa, /*shared=*/false, 5);
  for (std::uint64_t e = 0; e < 30; ++e) run_keepaway_episode(task, keepers, e);
  save_agents(dir.file("team.bin"), keepers.weight_sets(), {task.spec(), 5, 30});
  LoadedAgent loaded = load_agent(dir.file("team.bin"));
  ASSERT_EQ(loaded.others.size(), 2u);
  EXPECT_EQ(loaded.agent->weights(), keepers.agent(0).weights());
  EXPECT_EQ(loaded.others[1]->weights(), keepers.agent(2).weights());
  EXPECT_NE(keepers.agent(0).weights(), keepers.agent(1).weights());
  std::vector<std::unique_ptr<SarsaLambda>> two;
  two.push_back(std::move(loaded.agent));
  two.push_back(std::move(loaded.others[0]));
  EXPECT_THROW(SarsaKeepers(task.spec(), 3, std::move(two), 1), InputError);  // neither 1 nor 3 sets
}

}  // namespace
}  // namespace game::keepaway
