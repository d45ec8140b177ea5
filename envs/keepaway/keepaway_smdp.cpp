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
      max_cycles_(static_cast<long>(std::ceil(config.max_episode_seconds / kCycleSeconds))),
      full_perception_(config.perception == Perception::Full),
      look_at_(static_cast<std::size_t>(world_.num_players())) {
  for (int j = 0; j < world_.num_takers(); ++j) taker_ids_.push_back(world_.taker_id(j));
  for (int k = 0; k < world_.num_keepers(); ++k) keeper_ids_.push_back(k);
  if (!full_perception_)
    for (int id = 0; id < world_.num_players(); ++id) models_.emplace_back(config, id);
}

const WorldView& KeepawaySmdp::view_of(int id) const {
  if (full_perception_) return world_;
  return models_.at(static_cast<std::size_t>(id));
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
  reset_to(players, {kStartBallFromCorner, kStartBallFromCorner}, derive_seed(seed, seed_streams::kMovementNoise));
}

void KeepawaySmdp::reset_to(const std::vector<Point>& players, Point ball, std::uint64_t seed) {
  if (players.size() != static_cast<std::size_t>(world_.num_players()))
    throw InputError(fmt::format("keepaway: {} player positions given for {} players", players.size(), world_.num_players()));
  world_.place(players, ball);
  referee_.reset();
  rng_.reseed(seed);
  sight_rng_.reseed(derive_seed(seed, seed_streams::kSensorDraws));
  end_ = EpisodeEnd::None;
  last_pass_ = {};
  cycle_keeper_ = -1;
  std::fill(look_at_.begin(), look_at_.end(), world_.ball().position);
  perceive(true);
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
      teammates_ = keepers_by_distance(view_of(holder), holder);
      // A keeper whose pass of the last cycle left it the ball passes again, with no new
      // decision (KeepawayPlayer::keeperWithBall): the kick before was a repositioning one.
      if (last_pass_.keeper == holder && last_pass_.cycle == world_.cycle() - 1) {
        cycle_decided_ = false;
        run_cycle(holder, last_pass_.action);
        continue;
      }
      compute_state(view_of(holder), holder, state_);
      return;
    }
    run_cycle(-1, 0);
  }
}

namespace {

struct FastestKeeper {
  int keeper = -1;
  Interception plan;  // at the ball (0 cycles) for a keeper that has it
};

// The keeper fastest to the ball as `view` has it (WorldModel::getFastestInSetTo): the acting
// keeper, when one acts.
FastestKeeper fastest_keeper(const WorldView& view, int acting_keeper) {
  if (acting_keeper >= 0) return {acting_keeper, {}};
  FastestKeeper fastest;
  fastest.plan.cycles = std::numeric_limits<int>::max();
  for (int k = 0; k < view.num_keepers(); ++k) {
    const Interception plan = plan_interception(view, k);
    if (plan.cycles < fastest.plan.cycles) fastest = {k, plan};
  }
  return fastest;
}

// The direction a player looks: toward `target` as far as its neck turns, else along its body.
double gaze_of(const BodyState& body, const std::optional<Point>& target) {
  if (!target) return body.facing;
  const Point to = *target - body.position;
  const double turn = std::remainder(std::atan2(to.y, to.x) - body.facing, 2 * M_PI);
  return body.facing + std::clamp(turn, -kMaxNeckAngle, kMaxNeckAngle);
}

}  // namespace

void KeepawaySmdp::perceive(bool start) {
  // With 360-degree vision every direction but the exact back is in the cone, and the neck
  // decides nothing: the gaze is taken along the body.
  const bool restricted = config().perception == Perception::Server90;
  for (auto& model : models_) {
    const int id = model.self();
    const double gaze = restricted ? gaze_of(world_.player(id), look_at_[static_cast<std::size_t>(id)]) : world_.player(id).facing;
    if (start)
      model.reset(world_, gaze, sight_rng_);
    else
      model.update(world_, gaze, sight_rng_);
  }
}

bool KeepawaySmdp::search_ball(int id) {
  if (full_perception_) return false;
  const WorldModel& model = models_[static_cast<std::size_t>(id)];
  if (model.confidence(model.num_players()) >= kBallConfidenceThreshold) return false;
  // searchBall(): turn the body on by the view's width, the neck along it.
  world_.turn(id, turn_moment(model.player(id), visible_angle_deg(config().perception) * M_PI / 180.0));
  look_at_[static_cast<std::size_t>(id)].reset();
  return true;
}

void KeepawaySmdp::run_cycle(int acting_keeper, int action) {
  cycle_keeper_ = acting_keeper;
  cycle_action_ = action;
  if (acting_keeper >= 0) {
    const WorldView& view = view_of(acting_keeper);
    if (action == 0) {
      hold_ball(view, world_, acting_keeper, taker_ids_, kKeeperHoldRatio);
    } else {
      kick_to(view, world_, acting_keeper, view.player(teammates_[static_cast<std::size_t>(action - 1)]).position, kPassEndSpeed, taker_ids_);
      last_pass_ = {acting_keeper, action, world_.cycle()};
    }
    look_at_[static_cast<std::size_t>(acting_keeper)] = view.ball().position;
  }
  command_takers(command_keepers(acting_keeper));
  world_.step(rng_);
  perceive(false);
  end_ = referee_.judge(world_);
  if (end_ == EpisodeEnd::None && world_.cycle() >= max_cycles_) end_ = EpisodeEnd::TimeLimit;
  if (observer_) observer_(*this);
}

int KeepawaySmdp::command_keepers(int acting_keeper) {
  // KeepawayPlayer::keeper(), each keeper on its own view: the keeper fastest to the ball
  // intercepts (the one with the ball has acted already), looking at the ball; the rest get
  // open for a pass from where the ball will be when the fastest reaches it (keeperSupport),
  // looking at the field's centre. Keepers that share a view (all, with "full" perception)
  // share its fastest keeper and candidate points.
  const WorldView* planned = nullptr;
  const WorldView* candidates_for = nullptr;
  FastestKeeper fastest;
  GetOpenCandidates candidates;
  for (int k = 0; k < world_.num_keepers(); ++k) {
    if (k == acting_keeper) continue;
    const WorldView& view = view_of(k);
    if (&view != planned) {
      fastest = fastest_keeper(view, acting_keeper);
      planned = &view;
    }
    if (search_ball(k)) continue;
    if (fastest.keeper == k) {
      run_to_interception(view, world_, k, fastest.plan);
      look_at_[static_cast<std::size_t>(k)] = view.ball().position;
    } else {
      if (&view != candidates_for) {
        candidates = get_open_candidates(view, ball_after(view.ball(), fastest.plan.cycles), taker_ids_);
        candidates_for = &view;
      }
      get_open(view, world_, k, get_open_point(view, candidates, k));
      look_at_[static_cast<std::size_t>(k)] = view.centre();
    }
  }
  return planned ? fastest.keeper : acting_keeper;  // no view planned: the acting keeper is every keeper
}

void KeepawaySmdp::command_takers(int shared_fastest) {
  // KeepawayPlayer::taker(), each taker on its own view, the takers ranked by distance to the
  // ball: the nearest holds a ball it can kick; beyond the two nearest they mark the most open
  // keeper; a taker that sees another taker at the ball (the nearest player to it, within
  // kicking range) turns to the ball, its neck along its body; the rest intercept. Each looks
  // at the ball (turnNeckToObject) unless said otherwise.
  constexpr int kChasers = 2;
  for (int t : taker_ids_) {
    if (search_ball(t)) continue;
    const WorldView& view = view_of(t);
    const Point ball = view.ball().position;
    auto to_ball = [&](int id) { return distance(view.player(id).position, ball); };
    int rank = 0;  // among the takers, ties by id (a stable sort's order)
    for (int o : taker_ids_)
      if (o != t && (to_ball(o) < to_ball(t) || (to_ball(o) == to_ball(t) && o < t))) ++rank;
    int nearest_player = 0;
    for (int p = 1; p < view.num_players(); ++p)
      if (to_ball(p) < to_ball(nearest_player)) nearest_player = p;
    std::optional<Point> look = ball;
    if (rank == 0 && view.ball_kickable_by(t)) {
      hold_ball(view, world_, t, keeper_ids_, kTakerHoldRatio);
    } else if (rank >= kChasers) {
      const int fastest = full_perception_ ? shared_fastest : fastest_keeper(view, cycle_keeper_).keeper;
      mark(view, world_, t, most_open_keeper(view, fastest, taker_ids_));
    } else if (nearest_player != t && !view.is_keeper(nearest_player) && view.ball_kickable_by(nearest_player)) {
      turn_body_to(view, world_, t, ball_after(view.ball(), 1));
      look.reset();
    } else {
      intercept(view, world_, t);
    }
    look_at_[static_cast<std::size_t>(t)] = look;
  }
}

}  // namespace game::keepaway
