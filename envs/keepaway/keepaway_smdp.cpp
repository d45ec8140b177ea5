#include "envs/keepaway/keepaway_smdp.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "envs/keepaway/server_constants.h"
#include "envs/keepaway/skills.h"
#include "util/errors.h"
#include "util/seed_streams.h"

namespace game::keepaway {

KeepawaySmdp::KeepawaySmdp(const KeepawayConfig& config)
    : world_(config),
      spec_(keepaway_task_spec(config)),
      layout_{config.keepers, config.takers},
      max_cycles_(static_cast<long>(std::ceil(config.max_episode_seconds / kCycleSeconds))) {
  for (int j = 0; j < world_.num_takers(); ++j) taker_ids_.push_back(world_.taker_id(j));
  for (int k = 0; k < world_.num_keepers(); ++k) keeper_ids_.push_back(k);
}

double KeepawaySmdp::seconds() const { return static_cast<double>(cycle()) * kCycleSeconds; }

void KeepawaySmdp::reset(std::uint64_t seed) {
  // The server's KeepawayRef::resetField(): keeper slots from a drawn one on, slot 0..2 in the
  // corners (0, 0), (L, 0), (L, L), further slots near the centre; every taker in (0, L).
  Rng draw(seed);
  const double side = config().field_size;
  const int keepers = config().keepers;
  auto spread = [&] { return draw.uniform(0, kStartSpread); };
  std::vector<Point> players;
  int slot = static_cast<int>(draw.below(static_cast<std::uint64_t>(keepers)));
  for (int i = 0; i < keepers; ++i, slot = (slot + 1) % keepers) {
    switch (slot) {
      case 0:
        players.push_back({spread(), spread()});
        break;
      case 1:
        players.push_back({side - spread(), spread()});
        break;
      case 2:
        players.push_back({side - spread(), side - spread()});
        break;
      default: {
        const Point c = world_.centre();
        players.push_back({c.x + draw.uniform(-kStartCentreSpread, kStartCentreSpread), c.y + draw.uniform(-kStartCentreSpread, kStartCentreSpread)});
      }
    }
  }
  for (int j = 0; j < config().takers; ++j) players.push_back({spread(), side - spread()});
  reset_to(players, {kStartBallFromCorner, kStartBallFromCorner}, derive_seed(seed, seed_streams::kKeepawayNoise));
}

void KeepawaySmdp::reset_to(const std::vector<Point>& players, Point ball, std::uint64_t seed) {
  if (players.size() != static_cast<std::size_t>(world_.num_players()))
    throw InputError(fmt::format("keepaway: {} player positions given for {} players", players.size(), world_.num_players()));
  world_.place(players, ball);
  referee_.reset();
  rng_.reseed(seed);
  end_ = EpisodeEnd::None;
  last_pass_ = {};
  cycle_keeper_ = -1;
  if (observer_) observer_(*this);
  run_until_decision();
}

void KeepawaySmdp::act(int action) {
  if (done()) throw InputError("keepaway: act() after the episode ended");
  if (action < 0 || action >= spec_.num_actions())
    throw InputError(fmt::format("keepaway: action {} out of range 0..{} for {}", action, spec_.num_actions() - 1, spec_.name));
  cycle_decided_ = true;
  run_cycle(decider_, action);
  run_until_decision();
}

void KeepawaySmdp::run_until_decision() {
  while (!done()) {
    // The keeper nearest the ball decides, if it can kick.
    int holder = -1;
    double nearest = std::numeric_limits<double>::infinity();
    for (int k = 0; k < world_.num_keepers(); ++k) {
      const double d = distance(world_.player(k).position, world_.ball().position);
      if (d <= kKickableDistance && d < nearest) {
        holder = k;
        nearest = d;
      }
    }
    if (holder >= 0) {
      decider_ = holder;
      teammates_ = keepers_by_distance(world_, holder);
      // A keeper whose pass of the last cycle left it the ball passes again, with no new
      // decision (KeepawayPlayer::keeperWithBall): the kick before was a repositioning one.
      if (last_pass_.keeper == holder && last_pass_.cycle == world_.cycle() - 1) {
        cycle_decided_ = false;
        run_cycle(holder, last_pass_.action);
        continue;
      }
      compute_state(world_, holder, state_);
      return;
    }
    run_cycle(-1, 0);
  }
}

void KeepawaySmdp::run_cycle(int acting_keeper, int action) {
  cycle_keeper_ = acting_keeper;
  cycle_action_ = action;
  if (acting_keeper >= 0) {
    if (action == 0) {
      hold_ball(world_, acting_keeper, taker_ids_, kKeeperHoldRatio);
    } else {
      kick_to(world_, acting_keeper, world_.player(teammates_[static_cast<std::size_t>(action - 1)]).position, kPassEndSpeed, taker_ids_);
      last_pass_ = {acting_keeper, action, world_.cycle()};
    }
  }
  const int fastest = command_keepers(acting_keeper);
  command_takers(fastest);
  world_.step(rng_);
  end_ = referee_.judge(world_);
  if (end_ == EpisodeEnd::None && world_.cycle() >= max_cycles_) end_ = EpisodeEnd::TimeLimit;
  if (observer_) observer_(*this);
}

int KeepawaySmdp::command_keepers(int acting_keeper) {
  // KeepawayPlayer::keeper(): the keeper fastest to the ball intercepts (the one with the ball
  // has acted already); the rest get open for a pass from where the ball will be when the
  // fastest reaches it (keeperSupport).
  int fastest = acting_keeper;
  Interception fastest_plan;  // at the ball, for the acting keeper
  if (acting_keeper < 0) {
    fastest_plan.cycles = std::numeric_limits<int>::max();
    for (int k = 0; k < world_.num_keepers(); ++k) {
      const Interception plan = plan_interception(world_, k);
      if (plan.cycles < fastest_plan.cycles) {
        fastest_plan = plan;
        fastest = k;
      }
    }
    run_to_interception(world_, fastest, fastest_plan);
  }
  const GetOpenCandidates candidates = get_open_candidates(world_, ball_after(world_.ball(), fastest_plan.cycles), taker_ids_);
  for (int k = 0; k < world_.num_keepers(); ++k)
    if (k != fastest) get_open(world_, k, get_open_point(world_, candidates, k));
  return fastest;
}

void KeepawaySmdp::command_takers(int fastest_keeper) {
  // KeepawayPlayer::taker(), per taker, with the takers ranked by distance to the ball: the
  // nearest holds a ball it can kick; beyond the two nearest they mark the most open keeper;
  // a taker that sees another taker at the ball (the nearest player to it, within kicking
  // range) turns to the ball; the rest intercept.
  std::vector<int>& takers = takers_by_ball_;
  takers = taker_ids_;
  const Point ball = world_.ball().position;
  std::stable_sort(takers.begin(), takers.end(),
                   [&](int a, int b) { return distance(world_.player(a).position, ball) < distance(world_.player(b).position, ball); });
  int nearest_player = 0;
  for (int p = 1; p < world_.num_players(); ++p)
    if (distance(world_.player(p).position, ball) < distance(world_.player(nearest_player).position, ball)) nearest_player = p;
  constexpr std::size_t kChasers = 2;
  const int marked = takers.size() > kChasers ? most_open_keeper(world_, fastest_keeper, taker_ids_) : -1;
  for (std::size_t r = 0; r < takers.size(); ++r) {
    const int t = takers[r];
    if (r == 0 && world_.ball_kickable_by(t)) {
      hold_ball(world_, t, keeper_ids_, kTakerHoldRatio);
    } else if (r >= kChasers) {
      mark(world_, t, marked);
    } else if (nearest_player != t && !world_.is_keeper(nearest_player) && world_.ball_kickable_by(nearest_player)) {
      turn_body_to(world_, t, ball_after(world_.ball(), 1));
    } else {
      intercept(world_, t);
    }
  }
}

}  // namespace game::keepaway
