#pragma once
// The players' hand-coded skills, after the UT keepaway framework (Stone et al. 2006): each
// turns the world as it is into this cycle's dash or kick. Keepers: hold, pass, intercept,
// get open. Takers: intercept, hold a ball they have taken, mark.

#include <cmath>
#include <vector>

#include "envs/keepaway/world.h"

namespace game::keepaway {

// Skill parameters, with their units.
inline constexpr double kHoldBallDistance = 0.65;    // m from the holder's centre, inside the kickable area
inline constexpr double kHoldFieldMargin = 0.5;     // m: a held ball stays this far inside the field
inline constexpr int kHoldDirections = 24;           // candidate spots around the holder
inline constexpr double kPassArrivalSpeed = 1.2;     // m/cycle: a pass reaches the teammate this fast
inline constexpr int kInterceptHorizon = 60;         // cycles of ball trajectory an interceptor looks ahead
inline constexpr double kInterceptReachMargin = 0.2; // m kept inside the kickable distance when planning
inline constexpr int kGetOpenGrid = 5;               // get open: 5 x 5 candidate points ...
inline constexpr double kGetOpenBorder = 0.15;       // ... inside the field less 15% on each side
inline constexpr double kGetOpenStopDistance = 1.5;  // m: a keeper this close to its point stops
inline constexpr double kPassLaneAngle = 15.0;       // degrees: a taker nearer than this to a lane blocks it
inline constexpr double kCongestionNearest = 0.1;    // m: congestion counts a player at least this far away
inline constexpr double kMarkDistance = 4.0;         // m from the marked keeper toward the ball
// A player turns before it dashes when its facing is off the target by more than
// max(kDashAngleTolerance, atan(kDashAngleReach / distance)): near targets need less precision.
inline constexpr double kDashAngleTolerance = 10.0 * M_PI / 180.0;  // radians
inline constexpr double kDashAngleReach = 1.0;                      // m

struct Interception {
  int cycles = 0;  // until the ball can be in kickable range; kInterceptHorizon + 1 if not in sight
  Point point;     // where to run
};
Interception plan_interception(const KeepawayWorld& world, int id);

// The turn (radians, within +-pi) that faces `target` from where the player drifts to.
double turn_needed(const BodyState& me, Point target);
// The unit vector of a player's facing.
Point facing_unit(const BodyState& me);
// Whether a player at `from` with unit `facing` faces `target` within the dash tolerance:
// max(kDashAngleTolerance, atan(kDashAngleReach / distance)).
bool facing_within_tolerance(Point from, Point facing, Point target);
// Turn toward `target` if facing too far off it, else dash toward it, arriving rather than
// overshooting; nothing within `stop_distance`.
void move_to(KeepawayWorld& world, int id, Point target, double stop_distance = 0.0);
void intercept(KeepawayWorld& world, int id);
// Keeps the ball in the kickable area where the opponents are least near (as they will be
// next cycle); the holder does not dash (it coasts to a stop).
void hold_ball(KeepawayWorld& world, int id, const std::vector<int>& opponents);
// Where hold_ball keeps the ball: of kHoldDirections spots kHoldBallDistance around `holder`
// and kHoldFieldMargin inside the field, the one farthest from the nearest of `threats`.
Point hold_spot(const KeepawayWorld& world, Point holder, const std::vector<Point>& threats);
// A taker that reaches the ball stops it: its kick cancels the ball's velocity.
// Kicks of a cycle apply in a random order, so a taker and a keeper at the ball each have their
// way half the time; the referee's possession rule decides.
void trap_ball(KeepawayWorld& world, int id);
// Kicks the ball toward `receiver` so that it arrives at about kPassArrivalSpeed:
// rolling distance d needs a start speed of kPassArrivalSpeed + (1 - kBallDecay) d.
void pass_ball(KeepawayWorld& world, int id, Point receiver);
Point pass_kick_velocity(Point ball, Point receiver);

// The least congested of the candidate points whose pass lane from the ball is clear of
// takers (the least congested of all if none is). Congestion is the sum of 1 / distance to
// `others` (teammates' positions or points they already chose) and to every taker.
// In two parts, so that what depends only on the ball and the takers is worked out once a
// cycle for all keepers getting open.
struct GetOpenCandidates {
  std::vector<Point> points;
  std::vector<bool> lane_clear;
  std::vector<double> taker_congestion;
};
GetOpenCandidates get_open_candidates(const KeepawayWorld& world);
Point get_open_point(const GetOpenCandidates& candidates, const std::vector<Point>& others);
// A marking taker's point: kMarkDistance from `keeper` toward the ball (half way if nearer).
Point mark_point(const KeepawayWorld& world, int keeper);

}  // namespace game::keepaway
