#include "envs/keepaway/skills.h"

#include <array>
#include <cmath>
#include <limits>

#include "envs/keepaway/server_constants.h"

namespace game::keepaway {

Point predicted_ball_position(const BodyState& ball, int cycles) {
  // Sum of v * decay^i for i < cycles.
  double factor = 0.0, term = 1.0;
  for (int i = 0; i < cycles; ++i) {
    factor += term;
    term *= kBallDecay;
  }
  return ball.position + factor * ball.velocity;
}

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

double reach_in_cycles(int cycles) {
  if (cycles <= 0) return 0.0;
  if (cycles > kInterceptHorizon) return kReach.back() + (cycles - kInterceptHorizon) * kPlayerSpeedMax;
  return kReach[static_cast<std::size_t>(cycles)];
}

Interception plan_interception(const KeepawayWorld& world, int id) {
  const Point me = world.player(id).position;
  const BodyState& ball = world.ball();
  const double in_reach = kKickableDistance - kInterceptReachMargin;
  Point where = ball.position;
  double factor = 0.0, term = 1.0;
  for (int k = 0; k <= kInterceptHorizon; ++k) {
    where = ball.position + factor * ball.velocity;
    if (distance(me, where) - in_reach <= kReach[static_cast<std::size_t>(k)]) return {k, where};
    factor += term;
    term *= kBallDecay;
  }
  return {kInterceptHorizon + 1, where};
}

void move_to(KeepawayWorld& world, int id, Point target, double stop_distance) {
  const BodyState& me = world.player(id);
  const Point to_target = target - me.position;
  if (norm(to_target) <= stop_distance) return;
  // The velocity that lands on the target next cycle, within the top speed; dash the difference.
  const Point wanted = clamp_length(to_target, kPlayerSpeedMax);
  world.dash(id, wanted - me.velocity);
}

void intercept(KeepawayWorld& world, int id) { move_to(world, id, plan_interception(world, id).point); }

void hold_ball(KeepawayWorld& world, int id, const std::vector<int>& opponents) {
  const BodyState& me = world.player(id);
  double nearest = std::numeric_limits<double>::infinity();
  Point away = world.ball().position - me.position;  // no opponent: keep the ball where it is
  for (int o : opponents) {
    const double d = distance(world.player(o).position, me.position);
    if (d < nearest) {
      nearest = d;
      away = me.position - world.player(o).position;
    }
  }
  if (norm(away) == 0) away = {1.0, 0.0};
  world.dash(id, -1.0 * me.velocity);  // stop: the next cycle's position is this one
  world.kick(id, hold_spot(world, me.position, away) - world.ball().position);  // the ball covers this in the coming cycle
}

Point hold_spot(const KeepawayWorld& world, Point holder, Point away) {
  // Straight away from the opponent if that stays in the field; else the nearest direction
  // (turning both ways in steps) that does.
  const double side = world.field_size();
  auto inside = [&](Point p) {
    return p.x >= kHoldFieldMargin && p.y >= kHoldFieldMargin && p.x <= side - kHoldFieldMargin && p.y <= side - kHoldFieldMargin;
  };
  const Point unit = with_length(away, 1.0);
  constexpr int kTurns = 12;  // 15 degree steps up to 180
  for (int step = 0; step <= kTurns; ++step) {
    for (int sign : {1, -1}) {
      const double a = sign * step * M_PI / kTurns;
      const Point dir{unit.x * std::cos(a) - unit.y * std::sin(a), unit.x * std::sin(a) + unit.y * std::cos(a)};
      const Point spot = holder + kHoldBallDistance * dir;
      if (inside(spot)) return spot;
      if (step == 0) break;
    }
  }
  return holder;  // a holder outside the field has no good spot; keep the ball at its feet
}

void trap_ball(KeepawayWorld& world, int id) {
  world.dash(id, -1.0 * world.player(id).velocity);
  world.kick(id, Point{});
}

Point pass_kick_velocity(Point ball, Point receiver) {
  const double d = distance(ball, receiver);
  const double speed = std::min(kBallSpeedMax, kPassArrivalSpeed + (1.0 - kBallDecay) * d);
  return with_length(receiver - ball, speed);
}

void pass_ball(KeepawayWorld& world, int id, Point receiver) {
  world.kick(id, pass_kick_velocity(world.ball().position, receiver));
}

Point get_open_point(const KeepawayWorld& world, const std::vector<Point>& others) {
  static const double kCosPassLaneAngle = std::cos(kPassLaneAngle * M_PI / 180.0);  // compare cosines, not angles
  const double side = world.field_size();
  const double low = kGetOpenBorder * side, span = (1.0 - 2.0 * kGetOpenBorder) * side;
  const Point ball = world.ball().position;
  Point best;
  bool best_clear = false;
  double best_congestion = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kGetOpenGrid; ++i) {
    for (int j = 0; j < kGetOpenGrid; ++j) {
      const Point p{low + span * i / (kGetOpenGrid - 1), low + span * j / (kGetOpenGrid - 1)};
      bool clear = true;
      double congestion = 0.0;
      for (int t = 0; t < world.num_takers(); ++t) {
        const Point taker = world.player(world.taker_id(t)).position;
        if (distance(taker, ball) < distance(p, ball) && cos_angle(p, ball, taker) > kCosPassLaneAngle) clear = false;
        congestion += 1.0 / std::max(distance(p, taker), 0.1);
      }
      for (const Point& q : others) congestion += 1.0 / std::max(distance(p, q), 0.1);
      if ((clear && !best_clear) || (clear == best_clear && congestion < best_congestion)) {
        best = p;
        best_clear = clear;
        best_congestion = congestion;
      }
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
