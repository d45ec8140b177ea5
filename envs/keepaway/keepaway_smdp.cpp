#include "envs/keepaway/keepaway_smdp.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "envs/keepaway/server_constants.h"
#include "envs/keepaway/skills.h"
#include "util/errors.h"

namespace game::keepaway {

KeepawaySmdp::KeepawaySmdp(const KeepawayConfig& config)
    : world_(config),
      spec_(keepaway_task_spec(config)),
      layout_{config.keepers, config.takers},
      max_cycles_(static_cast<long>(std::ceil(config.max_episode_seconds / kCycleSeconds))) {
  for (int j = 0; j < world_.num_takers(); ++j) taker_ids_.push_back(world_.taker_id(j));
}

double KeepawaySmdp::seconds() const { return static_cast<double>(cycle()) * kCycleSeconds; }

void KeepawaySmdp::reset(std::uint64_t seed) {
  Rng draw(seed);
  const double side = config().field_size;
  const std::array<Point, 4> corners{Point{0, 0}, Point{side, 0}, Point{side, side}, Point{0, side}};
  const int rotation = static_cast<int>(draw.below(4));
  auto corner = [&](int k) { return corners[static_cast<std::size_t>((k + rotation) % 4)]; };
  // A unit step from a corner toward the centre, per axis.
  auto inward = [&](Point c) { return Point{c.x == 0 ? 1.0 : -1.0, c.y == 0 ? 1.0 : -1.0}; };
  auto near_corner = [&](int k) {
    const Point c = corner(k), in = inward(c);
    return Point{c.x + in.x * draw.uniform(0, kStartSpread), c.y + in.y * draw.uniform(0, kStartSpread)};
  };
  std::vector<Point> players;
  for (int i = 0; i < config().keepers; ++i) {
    if (i < 3) {
      players.push_back(near_corner(i));
    } else {
      const Point c = world_.centre();
      players.push_back({c.x + draw.uniform(-kStartSpread, kStartSpread), c.y + draw.uniform(-kStartSpread, kStartSpread)});
    }
  }
  for (int j = 0; j < config().takers; ++j) players.push_back(near_corner(3));
  const Point in = inward(corner(0));
  const double along = kStartBallFromCorner / std::sqrt(2.0);
  const Point ball{corner(0).x + in.x * along, corner(0).y + in.y * along};
  reset_to(players, ball, derive_seed(seed, 1));
}

void KeepawaySmdp::reset_to(const std::vector<Point>& players, Point ball, std::uint64_t seed) {
  if (players.size() != static_cast<std::size_t>(world_.num_players()))
    throw InputError(fmt::format("keepaway: {} player positions given for {} players", players.size(), world_.num_players()));
  world_.place(players, ball);
  referee_.reset();
  rng_.reseed(seed);
  end_ = EpisodeEnd::None;
  if (observer_) observer_(*this);
  run_until_decision();
}

void KeepawaySmdp::act(int action) {
  if (done()) throw InputError("keepaway: act() after the episode ended");
  if (action < 0 || action >= spec_.num_actions())
    throw InputError(fmt::format("keepaway: action {} out of range 0..{} for {}", action, spec_.num_actions() - 1, spec_.name));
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
      compute_state(world_, holder, state_);
      return;
    }
    run_cycle(-1, 0);
  }
}

void KeepawaySmdp::run_cycle(int acting_keeper, int action) {
  if (acting_keeper >= 0) {
    if (action == 0) {
      hold_ball(world_, acting_keeper, taker_ids_);
    } else {
      pass_ball(world_, acting_keeper, world_.player(teammates_[static_cast<std::size_t>(action - 1)]).position);
    }
  }
  command_keepers(acting_keeper);
  command_takers();
  world_.step(rng_);
  end_ = referee_.judge(world_);
  if (end_ == EpisodeEnd::None && world_.cycle() >= max_cycles_) end_ = EpisodeEnd::TimeLimit;
  if (observer_) observer_(*this);
}

void KeepawaySmdp::command_keepers(int acting_keeper) {
  // With the ball loose, the keeper who can reach it first intercepts; the rest get open,
  // each keeping clear of the points its teammates already chose.
  int fastest = -1;
  Interception fastest_plan;
  if (acting_keeper < 0) {
    fastest_plan.cycles = std::numeric_limits<int>::max();
    for (int k = 0; k < world_.num_keepers(); ++k) {
      const Interception plan = plan_interception(world_, k);
      if (plan.cycles < fastest_plan.cycles) {
        fastest_plan = plan;
        fastest = k;
      }
    }
  }
  spots_.clear();
  for (int k = 0; k < world_.num_keepers(); ++k) spots_.push_back(world_.player(k).position);
  std::vector<Point> others;
  const GetOpenCandidates candidates = get_open_candidates(world_);
  for (int k = 0; k < world_.num_keepers(); ++k) {
    if (k == acting_keeper) continue;
    if (k == fastest) {
      move_to(world_, k, fastest_plan.point);  // what intercept() does, with the plan in hand
      continue;
    }
    others.clear();
    for (int o = 0; o < world_.num_keepers(); ++o)
      if (o != k) others.push_back(spots_[static_cast<std::size_t>(o)]);
    const Point spot = get_open_point(candidates, others);
    spots_[static_cast<std::size_t>(k)] = spot;
    move_to(world_, k, spot, kGetOpenStopDistance);
  }
}

void KeepawaySmdp::command_takers() {
  // The two takers nearest the ball go for it (trapping it once they reach it); any others
  // mark the most open keepers, the nearest keeper to the ball excepted.
  std::vector<int> takers = taker_ids_;
  const Point ball = world_.ball().position;
  std::stable_sort(takers.begin(), takers.end(),
                   [&](int a, int b) { return distance(world_.player(a).position, ball) < distance(world_.player(b).position, ball); });
  constexpr std::size_t kChasers = 2;
  for (std::size_t r = 0; r < std::min(kChasers, takers.size()); ++r) {
    if (world_.ball_kickable_by(takers[r]))
      trap_ball(world_, takers[r]);
    else
      intercept(world_, takers[r]);
  }
  if (takers.size() <= kChasers) return;
  std::vector<int> open;
  for (int k = 0; k < world_.num_keepers(); ++k) open.push_back(k);
  std::stable_sort(open.begin(), open.end(), [&](int a, int b) { return distance(world_.player(a).position, ball) < distance(world_.player(b).position, ball); });
  open.erase(open.begin());  // the keeper at the ball is the chasers' business
  // Openness counts the chasers only: counting the markers too would make a marked keeper
  // look closed, send its marker to another, and have markers dither between keepers.
  auto openness = [&](int k) {
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t r = 0; r < kChasers; ++r) d = std::min(d, distance(world_.player(k).position, world_.player(takers[r]).position));
    return d;
  };
  std::stable_sort(open.begin(), open.end(), [&](int a, int b) { return openness(a) > openness(b); });
  for (std::size_t r = kChasers; r < takers.size(); ++r)
    move_to(world_, takers[r], mark_point(world_, open[(r - kChasers) % open.size()]));
}

}  // namespace game::keepaway
