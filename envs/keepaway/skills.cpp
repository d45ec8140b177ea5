#include "envs/keepaway/skills.h"

#include <array>
#include <cmath>
#include <limits>

#include "envs/keepaway/server_constants.h"

namespace game::keepaway {

namespace {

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

}  // namespace

Interception plan_interception(const KeepawayWorld& world, int id) {
  const Point me = world.player(id).position;
  const BodyState& ball = world.ball();
  const double in_reach = kKickableDistance - kInterceptReachMargin;
  Point where = ball.position;
  double factor = 0.0, term = 1.0;
  const BodyState& body = world.player(id);
  const Point from = body.position + body.velocity, facing = facing_unit(body);
  for (int k = 0; k <= kInterceptHorizon; ++k) {
    where = ball.position + factor * ball.velocity;
    const double gap = distance(me, where) - in_reach;
    // A cycle to turn first, unless already facing the point (or already there).
    const int turning = gap > 0 && !facing_within_tolerance(from, facing, where) ? 1 : 0;
    if (gap <= (k >= turning ? kReach[static_cast<std::size_t>(k - turning)] : 0.0)) return {k, where};
    factor += term;
    term *= kBallDecay;
  }
  return {kInterceptHorizon + 1, where};
}

double turn_needed(const BodyState& me, Point target) {
  const Point to_target = target - (me.position + me.velocity);
  return std::remainder(std::atan2(to_target.y, to_target.x) - me.facing, 2 * M_PI);
}

Point facing_unit(const BodyState& me) { return {std::cos(me.facing), std::sin(me.facing)}; }

bool facing_within_tolerance(Point from, Point facing, Point target) {
  // Cosines instead of angles (this runs for every cycle of every interception plan):
  // angle <= max(kDashAngleTolerance, atan(reach / d)) iff cos(angle) >= min(cos tolerance, d / hypot(reach, d)).
  static const double kCosTolerance = std::cos(kDashAngleTolerance);
  const Point to_target = target - from;
  const double d = norm(to_target);
  if (d == 0) return true;
  return dot(to_target, facing) / d >= std::min(kCosTolerance, d / std::sqrt(kDashAngleReach * kDashAngleReach + d * d));
}

void move_to(KeepawayWorld& world, int id, Point target, double stop_distance) {
  const BodyState& me = world.player(id);
  // Plan from where the player drifts to this cycle.
  const Point to_target = target - (me.position + me.velocity);
  const double d = norm(to_target);
  if (distance(target, me.position) <= stop_distance) return;
  if (!facing_within_tolerance(me.position + me.velocity, facing_unit(me), target)) {
    world.turn(id, turn_needed(me, target));
    return;
  }
  // The speed along the facing that lands on the target, within the top speed; dash the difference.
  const Point facing{std::cos(me.facing), std::sin(me.facing)};
  const double wanted = std::min(d, kPlayerSpeedMax);
  world.dash(id, (wanted - dot(me.velocity, facing)) / kPlayerAccelMax);
}

void intercept(KeepawayWorld& world, int id) { move_to(world, id, plan_interception(world, id).point); }

void hold_ball(KeepawayWorld& world, int id, const std::vector<int>& opponents) {
  // No dash: the holder coasts to a stop (its velocity decays by kPlayerDecay a cycle).
  std::vector<Point> threats;
  for (int o : opponents) threats.push_back(world.player(o).position + world.player(o).velocity);
  world.kick(id, hold_spot(world, world.player(id).position + world.player(id).velocity, threats) - world.ball().position);
}

Point hold_spot(const KeepawayWorld& world, Point holder, const std::vector<Point>& threats) {
  // The candidate spot around the holder farthest from the nearest threat, kept inside the field.
  Point best = holder;
  double best_margin = -1.0;
  for (int k = 0; k < kHoldDirections; ++k) {
    const double a = 2 * M_PI * k / kHoldDirections;
    const Point spot = holder + Point{kHoldBallDistance * std::cos(a), kHoldBallDistance * std::sin(a)};
    if (!world.inside_field(spot, kHoldFieldMargin)) continue;
    double margin = std::numeric_limits<double>::infinity();
    for (const Point& t : threats) margin = std::min(margin, distance(spot, t));
    if (margin > best_margin) {
      best_margin = margin;
      best = spot;
    }
  }
  return best;  // a holder outside the field has no spot in it: the ball stays at its feet
}

void trap_ball(KeepawayWorld& world, int id) { world.kick(id, Point{}); }

Point pass_kick_velocity(Point ball, Point receiver) {
  const double d = distance(ball, receiver);
  const double speed = std::min(kBallSpeedMax, kPassArrivalSpeed + (1.0 - kBallDecay) * d);
  return with_length(receiver - ball, speed);
}

void pass_ball(KeepawayWorld& world, int id, Point receiver) {
  world.kick(id, pass_kick_velocity(world.ball().position, receiver));
}

GetOpenCandidates get_open_candidates(const KeepawayWorld& world) {
  static const double kCosPassLaneAngle = std::cos(kPassLaneAngle * M_PI / 180.0);  // compare cosines, not angles
  const double side = world.field_size();
  const double low = kGetOpenBorder * side, span = (1.0 - 2.0 * kGetOpenBorder) * side;
  const Point ball = world.ball().position;
  GetOpenCandidates c;
  for (int i = 0; i < kGetOpenGrid; ++i) {
    for (int j = 0; j < kGetOpenGrid; ++j) {
      const Point p{low + span * i / (kGetOpenGrid - 1), low + span * j / (kGetOpenGrid - 1)};
      const double to_point = distance(p, ball);
      bool clear = true;
      double congestion = 0.0;
      for (int t = 0; t < world.num_takers(); ++t) {
        const Point taker = world.player(world.taker_id(t)).position;
        if (clear && distance(taker, ball) < to_point && cos_angle(p, ball, taker) > kCosPassLaneAngle) clear = false;
        congestion += 1.0 / std::max(distance(p, taker), kCongestionNearest);
      }
      c.points.push_back(p);
      c.lane_clear.push_back(clear);
      c.taker_congestion.push_back(congestion);
    }
  }
  return c;
}

Point get_open_point(const GetOpenCandidates& candidates, const std::vector<Point>& others) {
  Point best;
  bool best_clear = false;
  double best_congestion = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < candidates.points.size(); ++k) {
    const Point p = candidates.points[k];
    const bool clear = candidates.lane_clear[k];
    if (best_clear && !clear) continue;
    double congestion = candidates.taker_congestion[k];
    for (const Point& q : others) congestion += 1.0 / std::max(distance(p, q), kCongestionNearest);
    if ((clear && !best_clear) || congestion < best_congestion) {
      best = p;
      best_clear = clear;
      best_congestion = congestion;
    }
  }
  return best;
}

Point mark_point(const KeepawayWorld& world, int keeper) {
  const Point k = world.player(keeper).position;
  const Point to_ball = world.ball().position - k;
  return k + with_length(to_ball, std::min(kMarkDistance, norm(to_ball) / 2));
}

}  // namespace game::keepaway
