#pragma once
// The RoboCup soccer server's constants that Keepaway depends on (rcssserver defaults, as the
// UT keepaway framework runs it), each with its unit. The server counts time in cycles of
// 100 ms and speeds in metres per cycle; we keep its units so every figure here can be checked
// against server.conf, and convert to SI only where Box2D sees them (world.cpp).

namespace game::keepaway {

inline constexpr double kCycleSeconds = 0.1;  // s per simulation cycle

// Ball.
inline constexpr double kBallRadius = 0.085;   // m
inline constexpr double kBallDecay = 0.94;     // velocity kept per cycle
inline constexpr double kBallSpeedMax = 3.0;   // m/cycle
inline constexpr double kBallRand = 0.05;      // movement noise: each velocity component += U(-r, r) * |v|

// Players (keepers and takers are the same player type).
inline constexpr double kPlayerRadius = 0.3;         // m
inline constexpr double kPlayerDecay = 0.4;          // velocity kept per cycle
inline constexpr double kPlayerSpeedMax = 1.0;       // m/cycle
inline constexpr double kPlayerAccelMax = 0.6;       // m/cycle^2: dash_power_rate 0.006 x max power 100
inline constexpr double kPlayerRand = 0.1;           // movement noise, as kBallRand
// Players dash only along their body's facing and turn instead of dashing: a turn command of
// moment m (at most 180 degrees) turns the body by m / (1 + kInertiaMoment * speed), speed in
// m/cycle, so a player at top speed turns at most 30 degrees a cycle.
inline constexpr double kInertiaMoment = 5.0;
inline constexpr double kKickableMargin = 0.7;       // m beyond the touching distance
// The ball is kickable while its centre is within this distance of the player's centre.
inline constexpr double kKickableDistance = kPlayerRadius + kBallRadius + kKickableMargin;  // 1.085 m
// The largest change of ball velocity one kick makes: kick_power_rate 0.027 x max power 100,
// scaled down by up to 25% the farther the ball is inside the kickable margin (the server's
// distance term; our players have no facing, so its direction term does not apply).
inline constexpr double kKickAccelMax = 2.7;  // m/cycle

// The keepaway referee: takers in kickable range of the ball for this many cycles take it.
inline constexpr int kTakerPossessionCycles = 4;

}  // namespace game::keepaway
