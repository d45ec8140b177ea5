// Keepaway on Box2D: the state variables, the referee, the skills, the SMDP and its policies,
// and learning keepers.

#include <gtest/gtest.h>

#include <cmath>

#include "envs/keepaway/keepaway_config.h"
#include "envs/keepaway/keepaway_decision_process.h"
#include "envs/keepaway/keeper_policy.h"
#include "envs/keepaway/referee.h"
#include "envs/keepaway/skills.h"
#include "envs/keepaway/state_features.h"
#include "envs/registry.h"
#include "rl/agent_file.h"
#include "rl/learning_defaults.h"
#include "rl/sarsa_deciders.h"
#include "test_support.h"
#include "util/errors.h"

namespace game::keepaway {
namespace {

KeepawayConfig quiet(const std::string& name) { return testing::quiet_keepaway(name); }

double mean_seconds(KeepawayDecisionProcess& task, KeeperPolicy& policy, int episodes, std::uint64_t seed) {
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
  // A field of at most two decimals: every file names its task by name(), which must give the
  // same field back (12.3456789 was written as 12.3457, a task no file could be read back as).
  EXPECT_EQ(parse_keepaway_name("keepaway-3v2-12.5x12.5").name(), "keepaway-3v2-12.5x12.5");
  EXPECT_EQ(parse_keepaway_name("keepaway-3v2-12.34x12.34").name(), "keepaway-3v2-12.34x12.34");
  EXPECT_THROW(parse_keepaway_name("keepaway-3v2-12.3456789x12.3456789"), InputError);
  EXPECT_EQ(task_spec("keepaway-4v3").num_state_variables(), 19);  // 4N + 2M - 3
  EXPECT_THROW(make_environment("keepaway-3v2"), InputError);      // an SMDP, not a step() task
}

TEST(KeepawayState, VariablesOnConstructedPositions) {
  // The exact state ("full" perception): the variables' definitions, not what a player sees.
  KeepawaySmdp task(quiet("keepaway-3v2-full"));
  // K1 (id 0) has the ball; id 2 is 6 m away, id 1 is 10 m away; taker id 4 is 3 m away, id 3 5 m.
  task.reset_to({{10, 10}, {20, 10}, {10, 16}, {13, 14}, {10, 7}}, {10.5, 10}, 1);
  ASSERT_EQ(task.decider(), 0);
  EXPECT_EQ(task.cycle(), 0);
  EXPECT_EQ(task.teammates(), (std::vector<int>{2, 1}));
  const std::vector<double> expected = {
      std::hypot(2.5, 2.5),  // dist(K1,C)
      6.0,
      10.0,  // dist(K1,K2), dist(K1,K3)
      3.0,
      5.0,  // dist(K1,T1), dist(K1,T2)
      std::hypot(2.5, 3.5),
      std::hypot(7.5, 2.5),  // dist(K2,C), dist(K3,C)
      std::hypot(2.5, 5.5),
      std::hypot(0.5, 1.5),  // dist(T1,C), dist(T2,C)
      std::hypot(3.0, 2.0),
      std::hypot(7.0, 4.0),  // min_dist(K2,T), min_dist(K3,T)
      std::acos(0.8) * 180 / M_PI,
      std::acos(0.6) * 180 / M_PI  // min_ang(K2,K1,T), min_ang(K3,K1,T)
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
  // 4 as the server's keepaway referee counts (ANCHORS.md), pinned here rather than read from
  // kTakerPossessionCycles, which this test checks.
  constexpr int kServerTakeCycles = 4;
  for (int cycle = 1; cycle <= kServerTakeCycles; ++cycle) {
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

// The hand-coded keeper reads a state of its layout's length, or refuses it (an empty or short
// one was read out of bounds: fixed_policy("handcoded", 1)([]) segfaulted Python).
TEST(KeepawayPolicies, TheHandCodedKeeperRefusesAStateOfAnotherLength) {
  KeepawaySmdp task(parse_keepaway_name("keepaway-3v2"));
  HandCodedKeeper keeper(task.layout());
  for (const std::size_t length : {std::size_t{0}, std::size_t{5}, std::size_t{14}}) {
    const std::string e = testing::message_of<InputError>([&] { keeper.choose(0, std::vector<double>(length, 1.0), 0); });
    EXPECT_NE(e.find("the hand-coded keeper of 3 vs 2 reads a state of 13 variables, got " + std::to_string(length)), std::string::npos) << e;
  }
  std::vector<double> not_a_number(13, 1.0);
  not_a_number[4] = std::nan("");
  EXPECT_NE(testing::message_of<InputError>([&] { keeper.choose(0, not_a_number, 0); }).find("state variable 4 is nan"), std::string::npos);
  task.reset(1);
  EXPECT_NO_THROW(keeper.choose(0, task.state(), 0));
}

TEST(KeepawaySmdp, SameSeedSameEpisodesOtherSeedOthers) {
  KeepawayDecisionProcess a(parse_keepaway_name("keepaway-3v2")), b(parse_keepaway_name("keepaway-3v2"));
  HandCodedKeeper pa(a.smdp().layout()), pb(b.smdp().layout());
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
  UniformRandomPolicy policy(task.spec().num_actions(), 3);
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
  KeepawayDecisionProcess task(config);
  HandCodedKeeper policy(task.smdp().layout());
  int cut = 0;
  for (int e = 0; e < 20; ++e) {
    const auto r = run_keepaway_episode(task, policy, static_cast<std::uint64_t>(e));
    EXPECT_LE(r.cycles, 10);
    cut += r.end == EpisodeEnd::TimeLimit;
  }
  EXPECT_GT(cut, 10);  // hand-coded keepers mostly keep the ball for a second
}

TEST(KeepawayPolicies, HandCodedKeepsTheBallLongerThanRandomAndRandomThanHold) {
  // Pinned to "full" perception, where the margins below were measured; the default
  // perception's ordering is KeepawayPerception's test.
  for (const char* name : {"keepaway-3v2-full", "keepaway-3v2-20x20-full", "keepaway-4v3-full"}) {
    KeepawayDecisionProcess task(parse_keepaway_name(name));
    auto random = make_fixed_policy("random", task.smdp(), 1);
    auto hold = make_fixed_policy("hold", task.smdp(), 1);
    auto handcoded = make_fixed_policy("handcoded", task.smdp(), 1);
    const double r = mean_seconds(task, *random, 200, 7), h = mean_seconds(task, *hold, 200, 7), c = mean_seconds(task, *handcoded, 200, 7);
    // Measured over 10 seeds of 200 episodes each (policy seeds 1-10, episode seeds 7-16):
    // hand-coded over random 2.57-3.13x in 3v2 on 25 x 25 m, 2.09-2.66x on 20 x 20 m,
    // 1.48-1.68x in 4v3 (where the third taker marks a keeper); random over always hold
    // 1.45-1.84x in all three. The thresholds sit well inside those ranges.
    EXPECT_GT(c, (std::string(name) == "keepaway-4v3-full" ? 1.25 : 1.8) * r) << name;
    EXPECT_GT(r, 1.2 * h) << name;
  }
  KeepawaySmdp task(parse_keepaway_name("keepaway-3v2"));
  EXPECT_THROW(make_fixed_policy("greedy", task, 1), InputError);
}

TEST(KeepawayLearning, SarsaDecidersBeatRandomWithinSixSimulatedHours) {
  // "full" perception, where the margin below was measured.
  KeepawayDecisionProcess process(parse_keepaway_name("keepaway-3v2-full"));
  KeepawaySmdp& task = process.smdp();
  const auto d = learning_defaults(task.spec());
  EXPECT_EQ(d.tile_coding.tilings, 32);
  EXPECT_EQ(d.tile_coding.tiles.front(), 9);  // 17.7 m / 2 m, the framework's width for dist(K1,C)
  EXPECT_EQ(d.tile_coding.tiles.back(), 18);  // 180 degrees / 10
  SarsaDeciders keepers(process, d.tile_coding, d.sarsa, /*shared=*/false, 5);
  double simulated = 0;
  for (std::uint64_t e = 0; simulated < 6 * 3600; ++e) simulated += run_keepaway_episode(process, keepers, derive_seed(9, 1, e)).seconds;
  keepers.set_learning(false);
  keepers.set_epsilon(0.0);
  UniformRandomPolicy random(task.spec().num_actions(), 5);
  const double learned = mean_seconds(process, keepers, 300, 77), baseline = mean_seconds(process, random, 300, 77);
  // Measured: 1.78-2.09x random over seeds 1-10 (game agent train --env keepaway-3v2 --hours 6
  // with per-keeper weights, then 300 greedy episodes); 1.5x is well inside that.
  EXPECT_GT(learned, 1.5 * baseline) << "learned " << learned << " s, random " << baseline << " s";
}

TEST(KeepawayLearning, SharedKeepersUpdateOneSetOfWeights) {
  KeepawayDecisionProcess process(parse_keepaway_name("keepaway-3v2"));
  KeepawaySmdp& task = process.smdp();
  const auto d = learning_defaults(task.spec());
  SarsaDeciders keepers(process, d.tile_coding, d.sarsa, /*shared=*/true, 5);
  for (std::uint64_t e = 0; e < 20; ++e) run_keepaway_episode(process, keepers, e);
  EXPECT_EQ(&keepers.agent(0).weights(), &keepers.agent(2).weights());
  EXPECT_EQ(keepers.weight_sets().size(), 1u);
  bool learned = false;
  for (double w : keepers.agent(1).weights()) learned |= w != 0;
  EXPECT_TRUE(learned);
}

TEST(KeepawayLearning, AgentFileKeepsEveryKeepersWeights) {
  game::testing::ScratchDir dir;
  KeepawayDecisionProcess process(parse_keepaway_name("keepaway-3v2"));
  KeepawaySmdp& task = process.smdp();
  const auto d = learning_defaults(task.spec());
  SarsaDeciders keepers(process, d.tile_coding, d.sarsa, /*shared=*/false, 5);
  for (std::uint64_t e = 0; e < 30; ++e) run_keepaway_episode(process, keepers, e);
  save_agents(dir.file("team.bin"), keepers.weight_sets(), {task.spec(), 5, 30});
  LoadedAgent loaded = load_agent(dir.file("team.bin"));
  ASSERT_EQ(loaded.others.size(), 2u);
  EXPECT_EQ(loaded.agent->weights(), keepers.agent(0).weights());
  EXPECT_EQ(loaded.others[1]->weights(), keepers.agent(2).weights());
  EXPECT_NE(keepers.agent(0).weights(), keepers.agent(1).weights());
  std::vector<std::unique_ptr<SarsaLambda>> two;
  two.push_back(std::move(loaded.agent));
  two.push_back(std::move(loaded.others[0]));
  EXPECT_THROW(SarsaDeciders(process, std::move(two), 1), InputError);  // neither 1 nor 3 sets
}

// The server's start layout (KeepawayRef::resetField), seen by the cycle observer before the
// first cycle: keepers from a drawn slot on, slots 0..2 within 3 m of the corners (0, 0),
// (L, 0), (L, L) on both axes, further keepers within 1 m of the centre, every taker within
// 3 m of (0, L), the ball at (4, 4). Every start slot is drawn.
TEST(KeepawaySmdp, StartsFromTheServersLayout) {
  for (const char* name : {"keepaway-4v3", "keepaway-3v2-20x20", "keepaway-5v4"}) {
    KeepawaySmdp task(parse_keepaway_name(name));
    const double side = task.config().field_size;
    const int keepers = task.config().keepers;
    std::vector<Point> start;
    Point ball;
    bool first = true;
    task.set_cycle_observer([&](const KeepawaySmdp& t) {
      if (!first) return;
      first = false;
      start.clear();
      for (int id = 0; id < t.world().num_players(); ++id) start.push_back(t.world().player(id).position);
      ball = t.world().ball().position;
    });
    // Slot of a keeper's start, -1 if it is in none.
    auto slot_of = [&](Point p) {
      auto near = [](double v, double edge) { return std::abs(v - edge) <= 3.0 + 1e-12; };
      if (near(p.x, 0) && near(p.y, 0)) return 0;
      if (near(p.x, side) && near(p.y, 0)) return 1;
      if (near(p.x, side) && near(p.y, side)) return 2;
      if (std::abs(p.x - side / 2) <= 1.0 + 1e-12 && std::abs(p.y - side / 2) <= 1.0 + 1e-12) return 3;
      return -1;
    };
    std::vector<int> first_slots(static_cast<std::size_t>(keepers), 0);
    for (std::uint64_t seed = 0; seed < 80; ++seed) {
      first = true;
      task.reset(seed);
      ASSERT_EQ(start.size(), static_cast<std::size_t>(task.world().num_players()));
      EXPECT_NEAR(ball.x, 4.0, 1e-12);
      EXPECT_NEAR(ball.y, 4.0, 1e-12);
      const int s0 = slot_of(start[0]);
      ASSERT_GE(s0, 0) << name << " seed " << seed;
      // Keeper i takes slot (s0' + i) mod N, where s0' is the drawn slot (slots 3.. share the centre).
      int drawn = -1;
      for (int candidate = 0; candidate < keepers && drawn < 0; ++candidate) {
        bool fits = true;
        for (int i = 0; i < keepers && fits; ++i) fits = slot_of(start[static_cast<std::size_t>(i)]) == std::min((candidate + i) % keepers, 3);
        if (fits) drawn = candidate;
      }
      ASSERT_GE(drawn, 0) << name << " seed " << seed << ": keepers are not in consecutive slots";
      ++first_slots[static_cast<std::size_t>(drawn)];
      for (int j = keepers; j < task.world().num_players(); ++j) {
        const Point p = start[static_cast<std::size_t>(j)];
        EXPECT_TRUE(p.x >= 0 && p.x <= 3.0 && p.y >= side - 3.0 && p.y <= side) << name << " taker at " << p.x << "," << p.y;
      }
    }
    // With 3 keepers every slot is a corner and the draw is identifiable; with more, slots 3..
    // look alike, but slots 0..2 must each be drawn.
    for (int s = 0; s < std::min(keepers, 3); ++s) EXPECT_GT(first_slots[static_cast<std::size_t>(s)], 0) << name << " slot " << s;
  }
}

// K1 at the ball, teammates 5 m north, 8 m south and 10 m east of it, takers far off.
std::vector<Point> pass_layout() { return {{12, 12}, {12.5, 17}, {12.5, 4}, {22.5, 12}, {2, 2}, {2, 23}, {23, 23}}; }

TEST(KeepawaySmdp, HoldLastsOneCycle) {
  KeepawaySmdp task(quiet("keepaway-4v3"));
  task.reset_to(pass_layout(), {12.6, 12}, 1);
  ASSERT_EQ(task.decider(), 0);
  ASSERT_EQ(task.cycle(), 0);
  for (int i = 1; i <= 3; ++i) {
    task.act(0);
    EXPECT_EQ(task.cycle(), i);  // the next decision comes one cycle later
    EXPECT_EQ(task.decider(), 0);
  }
}

// Pass k kicks the ball toward the k-th teammate in the decider's order (nearest first):
// the first cycle the ball moves fast, it heads for that teammate and for no other.
TEST(KeepawaySmdp, PassKGoesToTheKthNearestTeammate) {
  for (int k = 2; k <= 4; ++k) {
    KeepawaySmdp task(quiet("keepaway-4v3"));
    task.reset_to(pass_layout(), {12.6, 12}, 1);
    ASSERT_EQ(task.decider(), 0);
    ASSERT_EQ(task.teammates(), (std::vector<int>{1, 2, 3}));  // 5, 8 and 10.5 m away
    const std::vector<int> mates = task.teammates();
    double heading = std::nan("");
    task.set_cycle_observer([&](const KeepawaySmdp& t) {
      const Point v = t.world().ball().velocity;
      if (std::isnan(heading) && norm(v) > 0.5) heading = std::atan2(v.y, v.x);
    });
    task.act(k - 1);
    ASSERT_FALSE(std::isnan(heading)) << "Pass" << k << " never kicked the ball";
    int closest = -1;
    double best = 10;
    const Point from{12.6, 12};
    for (int m : mates) {
      const Point to = pass_layout()[static_cast<std::size_t>(m)];
      const double off = std::abs(std::remainder(std::atan2(to.y - from.y, to.x - from.x) - heading, 2 * M_PI));
      if (off < best) {
        best = off;
        closest = m;
      }
    }
    EXPECT_EQ(closest, mates[static_cast<std::size_t>(k - 2)]) << "Pass" << k;
    EXPECT_LT(best, 0.2) << "Pass" << k;  // within about 11 degrees of the teammate
  }
}

// A keeper's reward for a decision is the cycles until its own next decision (or the end),
// not until the next decision of any keeper. Independent learners, lambda 0, gamma 1, zero
// weights: each update adds alpha x reward to the value of the decision it ends.
TEST(KeepawayLearning, EachKeepersRewardCountsFromItsOwnLastDecision) {
  const KeepawayDecisionProcess process(parse_keepaway_name("keepaway-3v2"));
  const TaskSpec& spec = process.spec();
  const auto d = learning_defaults(spec);
  const double alpha = 0.25;
  auto at = [&](double f) {  // every variable at fraction f of its range
    std::vector<double> s;
    for (const auto& v : spec.state_variables) s.push_back(v.low + f * (v.high - v.low));
    return s;
  };
  const std::vector<double> s0 = at(0.1), s1 = at(0.5), s2 = at(0.9);
  for (const bool truncated : {false, true}) {
    SarsaDeciders keepers(process, d.tile_coding, {alpha, 0.0, 1.0, 0.0, 0.01}, /*shared=*/false, 1);
    keepers.begin_episode();
    const int a0 = keepers.choose(0, s0, 0);   // K0 decides at cycle 0
    const int a1 = keepers.choose(1, s1, 3);   // K1 at cycle 3
    const int a2 = keepers.choose(0, s2, 10);  // K0 again at 10: its reward is 10 cycles, not 7
    keepers.end_episode(12, truncated);
    auto q = [&](int keeper, const std::vector<double>& s, int a) { return keepers.agent(keeper).q_value(spec.scaled(s).data(), a); };
    EXPECT_NEAR(q(0, s0, a0), alpha * 10, 1e-9) << "truncated " << truncated;
    if (!truncated) {
      EXPECT_NEAR(q(1, s1, a1), alpha * 9, 1e-9);  // 12 - 3: the end counts from K1's own decision
      EXPECT_NEAR(q(0, s2, a2), alpha * 2, 1e-9);
    } else {
      // A cut-off episode is not terminal: no terminal update for any keeper.
      EXPECT_EQ(q(1, s1, a1), 0.0);
      EXPECT_EQ(q(0, s2, a2), 0.0);
    }
    EXPECT_EQ(q(2, s0, a0), 0.0);  // K2 never decided
  }
}

}  // namespace
}  // namespace game::keepaway
