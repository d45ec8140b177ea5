#pragma once
// The RoboCup soccer server's constants that Keepaway depends on (rcssserver defaults, as the
// UT keepaway framework runs it), each with its unit. The server counts time in cycles of
// 100 ms and speeds in metres per cycle; we keep its units so every figure here can be checked
// against server.conf, and convert to SI only where Box2D sees them (world.cpp).

namespace game::keepaway {

inline constexpr double kCycleSeconds = 0.1;  // s per simulation cycle

// Ball.
inline constexpr double kBallRadius = 0.085;  // m
inline constexpr double kBallDecay = 0.94;    // velocity kept per cycle
// ball_speed_max as the servers of the keepaway framework's time had it (rcssserver 9-11;
// 3.0 from version 12 on).
inline constexpr double kBallSpeedMax = 2.7;  // m/cycle
// ball_accel_max: the kicks of one cycle are summed and the sum is capped at this.
inline constexpr double kBallAccelMax = 2.7;  // m/cycle^2
inline constexpr double kBallRand = 0.05;     // movement noise: each velocity component += U(-r, r) * |v|

// Players (keepers and takers are the same player type).
inline constexpr double kPlayerRadius = 0.3;  // m
inline constexpr double kPlayerDecay = 0.4;   // velocity kept per cycle
// player_speed_max of that time (1.05 from version 13 on). A full dash (0.6) against the decay
// (0.4) tops out at 1.0 anyway, so the cap only bounds what collisions and noise add.
inline constexpr double kPlayerSpeedMax = 1.2;  // m/cycle
inline constexpr double kPlayerAccelMax = 0.6;  // m/cycle^2: dash_power_rate 0.006 x max power 100
inline constexpr double kPlayerRand = 0.1;      // movement noise, as kBallRand
// Players dash only along their body's facing and turn instead of dashing: a turn command of
// moment m (at most 180 degrees) turns the body by m (1 + U(-kPlayerRand, kPlayerRand)) /
// (1 + kInertiaMoment * speed), speed in m/cycle (rcssserver player.cpp Player::turn); the
// framework asks for the angle it wants times (1 + kInertiaMoment * speed), so it turns where
// it wants in one cycle below 0.8 m/cycle (BasicPlayer.cc turnBodyToPoint, getAngleForTurn).
inline constexpr double kInertiaMoment = 5.0;
inline constexpr double kKickableMargin = 0.7;  // m beyond the touching distance
// The ball is kickable while its centre is within this distance of the player's centre.
inline constexpr double kKickableDistance = kPlayerRadius + kBallRadius + kKickableMargin;  // 1.085 m
// The largest change of ball velocity one kick makes: kick_power_rate 0.027 x max power 100,
// times 1 - 0.25 dir/180 - 0.25 gap/kickable_margin, where dir is the angle (degrees) between
// the kicker's facing and the ball and gap the distance between their edges (rcssserver
// player.cpp Player::kick). kick_rand was 0 in the servers of that time.
inline constexpr double kKickAccelMax = 2.7;  // m/cycle
// Overlapping objects are pushed apart to touching and their velocities multiplied by this
// (rcssserver stadium.cpp Stadium::collisions, object.h MPObject::updateCollisionVel).
inline constexpr double kCollisionVelocityFactor = -0.1;
inline constexpr int kCollisionPasses = 10;  // the server's max_loop

// The keepaway referee: takers in kickable range of the ball for this many cycles take it.
inline constexpr int kTakerPossessionCycles = 4;

}  // namespace game::keepaway
