#include "envs/keepaway/skills.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "envs/keepaway/server_constants.h"

namespace game::keepaway {

namespace {

// How far a player starting from rest gets in k cycles of full dashes, k = 0..horizon.
std::array<double, kInterceptHorizon + 1> make_reach_table() {
  std::array<double, kInterceptHorizon + 1> reach{};
  double speed = 0.0, covered = 0.0;
  for (int k = 1; k <= kInterceptHorizon; ++k) {
    speed = std::min(speed + kPlayerAccelMax, kPlayerSpeedMax);
    covered += speed;
    reach[static_cast<std::size_t>(k)] = covered;
    speed *= kPlayerDecay;
  }
  return reach;
}

const std::array<double, kInterceptHorizon + 1> kReach = make_reach_table();

// Within kickTo(), a target behind the player nearer than this is run to backwards.
constexpr double kBackDashDistance = 2.5;  // m: predictCommandToMoveToPos(pos, n, 2.5)

double direction(Point v) { return std::atan2(v.y, v.x); }
Point polar(double length, double angle) { return {length * std::cos(angle), length * std::sin(angle)}; }
Point perpendicular(Point u) { return {-u.y, u.x}; }
double cross(Point a, Point b) { return a.x * b.y - a.y * b.x; }

// The kick of full `power` turned so that the ball's new velocity points along `direction`
// (accelerateBallToVelocity's asin correction), as far as the power allows.
Point full_power_along(Point ball_velocity, Point direction, double power) {
  const Point along = with_length(direction, 1.0);
  const double sideways = power > 0 ? std::clamp(dot(ball_velocity, perpendicular(along)) / power, -1.0, 1.0) : 0.0;
  return power * (std::sqrt(1.0 - sideways * sideways) * along - sideways * perpendicular(along));
}

// Where a player that does not dash is after `cycles` cycles (predictAgentPos(n, 0)).
Point coasting(const BodyState& me, int cycles) {
  Point p = me.position, v = me.velocity;
  for (int k = 0; k < cycles; ++k) {
    p = p + v;
    v = kPlayerDecay * v;
  }
  return p;
}

// The opponent nearest the ball among `opponents`, and its distance (-1 and infinity if none).
std::pair<int, double> nearest_to_ball(const KeepawayWorld& world, const std::vector<int>& opponents) {
  int best = -1;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int o : opponents) {
    const double d = distance(world.player(o).position, world.ball().position);
    if (d < best_distance) {
      best = o;
      best_distance = d;
    }
  }
  return {best, best_distance};
}

}  // namespace

Point facing_unit(const BodyState& me) { return {std::cos(me.facing), std::sin(me.facing)}; }

double turn_moment(const BodyState& me, double angle) {
  return std::clamp(std::remainder(angle, 2 * M_PI) * (1.0 + kInertiaMoment * norm(me.velocity)), -M_PI, M_PI);
}

void turn_body_to(KeepawayWorld& world, int id, Point target, int cycles) {
  const BodyState& me = world.player(id);
  world.turn(id, turn_moment(me, direction(target - coasting(me, cycles)) - me.facing));
}

void dash_to_point(KeepawayWorld& world, int id, Point target) {
  const BodyState& me = world.player(id);
  const Point facing = facing_unit(me);
  const double wanted = std::min(dot(target - me.position, facing), kPlayerSpeedMax);
  world.dash(id, (wanted - dot(me.velocity, facing)) / kPlayerAccelMax);
}

void move_to(KeepawayWorld& world, int id, Point target, double turn_angle) {
  const BodyState& me = world.player(id);
  const Point rolled_out = me.position + (1.0 / (1.0 - kPlayerDecay)) * me.velocity;
  if (std::abs(std::remainder(direction(target - rolled_out) - me.facing, 2 * M_PI)) < turn_angle)
    dash_to_point(world, id, target);
  else
    turn_body_to(world, id, target, 2);  // directTowards(): the turn that faces it once it has coasted
}

bool dashes_straight_to(Point from, Point facing, Point target) {
  const Point to_target = target - from;
  const double d = norm(to_target);
  if (d == 0) return true;
  const double lane = (d < 10.0 ? 0.9 : d < 20.0 ? 2.0 : 3.0) * kKickableDistance;
  if (std::abs(cross(facing, to_target)) > lane) return false;
  return dot(to_target, facing) >= 0 || d <= kBackDashDistance;
}

Interception plan_interception(const KeepawayWorld& world, int id) {
  const BodyState& body = world.player(id);
  const BodyState& ball = world.ball();
  const double in_reach = kKickableDistance - kInterceptReachMargin;
  const Point from = body.position + body.velocity, facing = facing_unit(body);
  // A ball that a keeper can kick goes where that keeper kicks it, not where it rolls: plan it
  // as standing. (The framework's players know the ball's velocity only from noisy, delayed
  // sights; with exact velocities, a held ball's one-cycle jumps would send interceptors
  // turning after points it never reaches.)
  bool controlled = false;
  for (int k = 0; k < world.num_keepers() && !controlled; ++k) controlled = k != id && world.ball_kickable_by(k);
  const Point velocity = controlled ? Point{} : ball.velocity;
  Point where = ball.position;
  double factor = 0.0, term = 1.0;
  for (int k = 0; k <= kInterceptHorizon; ++k) {
    const Point next = ball.position + factor * velocity;
    // Only points in the field, 1 m in (predictCommandToInterceptBall): past that, run for
    // where the ball leaves it.
    if (k > 0 && !world.inside_field(next, kInterceptFieldMargin)) return {kInterceptHorizon + 1, where};
    where = next;
    const double gap = distance(body.position, where) - in_reach;
    // A cycle to turn first, unless the point lies ahead (or the player is already there).
    const int turning = gap > 0 && !dashes_straight_to(from, facing, where) ? 1 : 0;
    if (gap <= (k >= turning ? kReach[static_cast<std::size_t>(k - turning)] : 0.0)) return {k, where};
    factor += term;
    term *= kBallDecay;
  }
  return {kInterceptHorizon + 1, where};
}

void run_to_interception(KeepawayWorld& world, int id, const Interception& plan) {
  const BodyState& me = world.player(id);
  if (dashes_straight_to(me.position + me.velocity, facing_unit(me), plan.point))
    dash_to_point(world, id, plan.point);
  else
    turn_body_to(world, id, plan.point);
}

void intercept(KeepawayWorld& world, int id) { run_to_interception(world, id, plan_interception(world, id)); }

void accelerate_ball_to_velocity(KeepawayWorld& world, int id, Point velocity) {
  const Point ball_velocity = world.ball().velocity;
  const double power = world.kick_power(id);
  const Point change = velocity - ball_velocity;
  if (norm(change) <= power) {
    world.kick(id, change);
    return;
  }
  world.kick(id, full_power_along(ball_velocity, velocity, power));
}

void freeze_ball(KeepawayWorld& world, int id) {
  const BodyState& me = world.player(id);
  const BodyState& ball = world.ball();
  const Point me_next = me.position + me.velocity;
  const Point stop = clamp_length(-1.0 * ball.velocity, world.kick_power(id));
  if (distance(ball.position + ball.velocity + stop, me_next) < 0.8 * kKickableDistance) {
    world.kick(id, stop);
    return;
  }
  const Point from_me = ball.position - me_next;
  const Point keep = me_next + with_length(from_me, std::min(0.7 * kKickableDistance, norm(from_me) - 0.1));
  accelerate_ball_to_velocity(world, id, keep - ball.position);
}

void kick_ball_close_to_body(KeepawayWorld& world, int id, double angle, double ratio) {
  const BodyState& me = world.player(id);
  const BodyState& ball = world.ball();
  const Point spot = me.position + me.velocity + polar(kPlayerRadius + kBallRadius + kKickableMargin * ratio, me.facing + angle);
  const Point shoot = spot - ball.position - ball.velocity;
  if (norm(shoot) > world.kick_power(id) && norm(ball.velocity) > 0.1) {
    freeze_ball(world, id);
    return;
  }
  world.kick(id, shoot);  // shortened to the kick's power
}

void hold_ball(KeepawayWorld& world, int id, const std::vector<int>& opponents, double ratio) {
  const BodyState& me = world.player(id);
  double angle = 0.0;  // in front, with nobody near
  const auto [opponent, d] = nearest_to_ball(world, opponents);
  if (opponent >= 0 && d < kHoldThreatDistance) {
    const BodyState& them = world.player(opponent);
    const double away = direction(me.position - them.position);
    // To the side the opponent does not face (sign(0) counts as negative, as the framework's).
    const double side = std::remainder(them.facing - away, 2 * M_PI) > 0 ? -1.0 : 1.0;
    angle = std::remainder(away + side * kHoldSideAngle - me.facing, 2 * M_PI);
  }
  // (The framework's holdBall also turns the body toward the opponents' goal when the ball sits
  // at one particular spot; Keepaway has no goal, so that branch is left out.)
  kick_ball_close_to_body(world, id, angle, ratio);
}

double kick_speed_to_travel(double distance, double end_speed) {
  if (end_speed < 1e-4) return distance * (1.0 - kBallDecay);
  const double cycles = std::log(distance * (1.0 / kBallDecay - 1.0) / end_speed + 1.0) / std::log(1.0 / kBallDecay);
  return end_speed * std::pow(1.0 / kBallDecay, std::rint(cycles));
}

void kick_to(KeepawayWorld& world, int id, Point target, double end_speed, const std::vector<int>& opponents) {
  const BodyState& me = world.player(id);
  const BodyState& ball = world.ball();
  const Point path = target - ball.position;
  Point wanted = with_length(path, kick_speed_to_travel(norm(path), end_speed));
  // A ball that would end inside the kicker next cycle is kicked past (or short of) its body.
  if (distance(me.position + me.velocity, ball.position + wanted) < kPlayerRadius + kBallRadius) {
    const Point along = with_length(wanted, 1.0);
    const double to_foot = dot(me.position - ball.position, along);
    const double length = norm(wanted) < to_foot ? to_foot - (kPlayerRadius + kBallRadius) : to_foot + (kPlayerRadius + kBallRadius);
    wanted = with_length(wanted, length);
  }
  const double power = world.kick_power(id);
  if (norm(wanted) > kBallSpeedMax) {
    const Point best = ball.velocity + full_power_along(ball.velocity, wanted, power);
    if (norm(best) > kFreezeFraction * kBallAccelMax)
      accelerate_ball_to_velocity(world, id, wanted);
    else if (power > kFreezeFraction * kKickAccelMax)
      freeze_ball(world, id);
    else
      kick_ball_close_to_body(world, id, 0.0, kCloseToBodyRatio);
    return;
  }
  const double needed = power > 0 ? norm(wanted - ball.velocity) / power : std::numeric_limits<double>::infinity();
  const bool pressed = nearest_to_ball(world, opponents).second < kPassPressedDistance;
  if (needed <= kPassPowerMargin || (pressed && needed <= kPassPowerMarginPressed))
    accelerate_ball_to_velocity(world, id, wanted);
  else
    kick_ball_close_to_body(world, id, 0.0, kCloseToBodyRatio);
}

Point ball_after(const BodyState& ball, int cycles) {
  return ball.position + ((1.0 - std::pow(kBallDecay, cycles)) / (1.0 - kBallDecay)) * ball.velocity;
}

int players_in_cone(const KeepawayWorld& world, const std::vector<int>& players, Point start, Point end) {
  const Point lane = end - start;
  const double length = norm(lane);
  if (length == 0) return 0;
  const Point along = (1.0 / length) * lane;
  int count = 0;
  for (int p : players) {
    const Point offset = world.player(p).position - start;
    const double ahead = dot(offset, along);
    if (ahead < 0 || ahead > length || norm(offset) >= length) continue;
    if (std::abs(cross(along, offset)) < kLaneConeWidth * ahead) ++count;
  }
  return count;
}

GetOpenCandidates get_open_candidates(const KeepawayWorld& world, Point pass_from, const std::vector<int>& takers) {
  const double side = world.field_size();
  const double low = kGetOpenBorder * side, span = (1.0 - 2.0 * kGetOpenBorder) * side;
  GetOpenCandidates c;
  for (int i = 0; i < kGetOpenGrid; ++i) {
    for (int j = 0; j < kGetOpenGrid; ++j) {
      const Point p{low + span * i / (kGetOpenGrid - 1), low + span * j / (kGetOpenGrid - 1)};
      if (players_in_cone(world, takers, pass_from, p) > 0) continue;
      double congestion = 0.0;
      for (int o = 0; o < world.num_players(); ++o) congestion += 1.0 / std::max(distance(p, world.player(o).position), kCongestionNearest);
      c.points.push_back(p);
      c.congestion.push_back(congestion);
    }
  }
  return c;
}

Point get_open_point(const KeepawayWorld& world, const GetOpenCandidates& candidates, int id) {
  Point best = world.centre();
  double best_congestion = 1000.0;  // the framework's starting bound
  const Point me = world.player(id).position;
  for (std::size_t k = 0; k < candidates.points.size(); ++k) {
    const Point p = candidates.points[k];
    const double congestion = candidates.congestion[k] - 1.0 / std::max(distance(p, me), kCongestionNearest);
    if (congestion < best_congestion) {
      best = p;
      best_congestion = congestion;
    }
  }
  return best;
}

void get_open(KeepawayWorld& world, int id, Point point) {
  if (distance(world.player(id).position, point) < kGetOpenStopDistance)
    turn_body_to(world, id, world.ball().position);
  else
    move_to(world, id, point, kGetOpenTurnAngle);
}

int most_open_keeper(const KeepawayWorld& world, int keeper_with_ball, const std::vector<int>& takers) {
  const Point from = world.player(keeper_with_ball).position;
  for (int k = 0; k < world.num_keepers(); ++k)
    if (k == keeper_with_ball || players_in_cone(world, takers, from, world.player(k).position) == 0) return k;
  return keeper_with_ball;
}

Point mark_point(const KeepawayWorld& world, int keeper) {
  const Point k = world.player(keeper).position;
  return k + with_length(world.ball().position - k, kMarkDistance);
}

void mark(KeepawayWorld& world, int id, int keeper) {
  const Point target = mark_point(world, keeper);
  const Point me = world.player(id).position;
  if (distance(me, target) >= kMarkArrived) {
    move_to(world, id, target, kMarkTurnAngle);
    return;
  }
  // Arrived: face 80 degrees off the keeper, on the ball's side.
  const double to_keeper = direction(world.player(keeper).position - me);
  const double ball_side = std::remainder(direction(world.ball().position - me) - to_keeper, 2 * M_PI) >= 0 ? 1.0 : -1.0;
  turn_body_to(world, id, me + polar(1.0, to_keeper + ball_side * kMarkFacingOffset));
}

}  // namespace game::keepaway
