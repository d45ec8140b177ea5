#include "envs/keepaway/world.h"

#include <algorithm>
#include <cmath>

#include <box2d/box2d.h>

#include "envs/keepaway/server_constants.h"

namespace game::keepaway {

namespace {

// Box2D measures length in units of kBox2dUnit metres and time in seconds, one Box2D step
// per cycle. With 2 m units a ball at top speed (3 m/cycle) moves 1.5 units a step, inside
// Box2D's b2_maxTranslation of 2 units, and b2_linearSlop (0.005 units) is 1 cm. (With 1 m
// units a cycle would need two steps, and Box2D's per-step timers cost a fifth of the run.)
constexpr double kBox2dUnit = 2.0;  // m
constexpr int kVelocityIterations = 8;
constexpr int kPositionIterations = 3;
// Player-player bumps lose most of their speed, as the server's collisions do (v *= -0.1).
constexpr float kPlayerRestitution = 0.1f;
constexpr float kPlayerDensity = 1.0f;  // kg/m^2; all players alike, so only ratios matter
constexpr std::uint16_t kPlayerCategory = 0x0001;
constexpr std::uint16_t kBallCategory = 0x0002;

b2Vec2 to_box2d_position(Point p) { return {static_cast<float>(p.x / kBox2dUnit), static_cast<float>(p.y / kBox2dUnit)}; }

b2Vec2 to_box2d_velocity(Point v_per_cycle) {
  const double scale = 1.0 / (kBox2dUnit * kCycleSeconds);
  return {static_cast<float>(v_per_cycle.x * scale), static_cast<float>(v_per_cycle.y * scale)};
}

b2Body* make_circle(b2World& world, double radius, std::uint16_t category, std::uint16_t mask, float restitution) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.fixedRotation = true;
  b2Body* body = world.CreateBody(&def);
  b2CircleShape shape;
  shape.m_radius = static_cast<float>(radius / kBox2dUnit);
  b2FixtureDef fixture;
  fixture.shape = &shape;
  fixture.density = kPlayerDensity;
  fixture.friction = 0.0f;
  fixture.restitution = restitution;
  fixture.filter.categoryBits = category;
  fixture.filter.maskBits = mask;
  body->CreateFixture(&fixture);
  return body;
}

}  // namespace

Point add_noise(Point velocity, double r, Rng& rng) {
  const double amplitude = r * norm(velocity);
  if (amplitude == 0) return velocity;
  return {velocity.x + rng.uniform(-amplitude, amplitude), velocity.y + rng.uniform(-amplitude, amplitude)};
}

KeepawayWorld::KeepawayWorld(const KeepawayConfig& config) : config_(config) {
  config_.validate();
  world_ = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));
  world_->SetAllowSleeping(false);  // every body moves every cycle; sleeping would only add state
  for (int p = 0; p < num_players(); ++p)
    player_bodies_.push_back(make_circle(*world_, kPlayerRadius, kPlayerCategory, kPlayerCategory, kPlayerRestitution));
  ball_body_ = make_circle(*world_, kBallRadius, kBallCategory, 0, 0.0f);
  players_.resize(static_cast<std::size_t>(num_players()));
  player_accel_.resize(players_.size());
  player_turn_.resize(players_.size());
}

KeepawayWorld::~KeepawayWorld() = default;

void KeepawayWorld::place(const std::vector<Point>& players, Point ball) {
  for (std::size_t p = 0; p < player_bodies_.size(); ++p) {
    player_bodies_[p]->SetTransform(to_box2d_position(players[p]), 0.0f);
    player_bodies_[p]->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
    player_accel_[p] = {};
    player_turn_[p] = 0.0;
  }
  ball_body_->SetTransform(to_box2d_position(ball), 0.0f);
  ball_body_->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  ball_accel_ = {};
  kicks_.clear();
  cycle_ = 0;
  sync_from_box2d();
  for (std::size_t p = 0; p < players_.size(); ++p) {
    players_[p].velocity = {};
    const Point to_ball = ball_.position - players_[p].position;
    players_[p].facing = std::atan2(to_ball.y, to_ball.x);
  }
  ball_.velocity = {};
}

void KeepawayWorld::dash(int id, double power) {
  const auto p = static_cast<std::size_t>(id);
  const double a = std::clamp(power, -1.0, 1.0) * kPlayerAccelMax;
  player_accel_[p] = {a * std::cos(players_[p].facing), a * std::sin(players_[p].facing)};
  player_turn_[p] = 0.0;
}

double KeepawayWorld::max_turn(int id) const { return M_PI / (1.0 + kInertiaMoment * norm(player(id).velocity)); }

void KeepawayWorld::turn(int id, double moment) {
  const auto p = static_cast<std::size_t>(id);
  player_turn_[p] = std::clamp(moment, -M_PI, M_PI) / (1.0 + kInertiaMoment * norm(players_[p].velocity));
  player_accel_[p] = {};
}

double KeepawayWorld::kick_power(int id) const {
  const double d = distance(player(id).position, ball_.position);
  if (d > kKickableDistance) return 0.0;
  const double inside_margin = std::max(0.0, d - kPlayerRadius - kBallRadius);
  return kKickAccelMax * (1.0 - 0.25 * inside_margin / kKickableMargin);
}

void KeepawayWorld::kick(int id, Point wanted_ball_velocity) {
  for (auto& k : kicks_)
    if (k.player == id) {
      k.wanted = wanted_ball_velocity;  // a player's later kick replaces its earlier one
      return;
    }
  kicks_.push_back({id, wanted_ball_velocity});
}

void KeepawayWorld::apply_kicks(Rng& rng) {
  // In a random order (as the server executes players' commands), each against the velocity
  // the earlier ones left.
  for (std::size_t i = kicks_.size(); i > 1; --i) std::swap(kicks_[i - 1], kicks_[rng.below(i)]);
  for (const auto& k : kicks_) {
    const double power = kick_power(k.player);
    if (power <= 0) continue;
    ball_accel_ = ball_accel_ + clamp_length(k.wanted - (ball_.velocity + ball_accel_), power);
  }
  kicks_.clear();
}

void KeepawayWorld::step(Rng& rng) {
  for (std::size_t p = 0; p < player_bodies_.size(); ++p) {
    Point v = clamp_length(players_[p].velocity + player_accel_[p], kPlayerSpeedMax);
    if (config_.noise) v = add_noise(v, kPlayerRand, rng);
    player_bodies_[p]->SetLinearVelocity(to_box2d_velocity(v));
    players_[p].facing = std::remainder(players_[p].facing + player_turn_[p], 2 * M_PI);
    player_accel_[p] = {};
    player_turn_[p] = 0.0;
  }
  apply_kicks(rng);
  Point v = clamp_length(ball_.velocity + ball_accel_, kBallSpeedMax);
  if (config_.noise) v = add_noise(v, kBallRand, rng);
  ball_body_->SetLinearVelocity(to_box2d_velocity(v));
  ball_accel_ = {};

  world_->Step(static_cast<float>(kCycleSeconds), kVelocityIterations, kPositionIterations);
  sync_from_box2d();
  for (auto& p : players_) p.velocity = kPlayerDecay * p.velocity;
  ball_.velocity = kBallDecay * ball_.velocity;
  ++cycle_;
}

void KeepawayWorld::sync_from_box2d() {
  auto read = [](const b2Body* body, BodyState& state) {
    const b2Vec2 p = body->GetPosition();
    const b2Vec2 v = body->GetLinearVelocity();
    state.position = {p.x * kBox2dUnit, p.y * kBox2dUnit};
    state.velocity = {v.x * kBox2dUnit * kCycleSeconds, v.y * kBox2dUnit * kCycleSeconds};
  };
  for (std::size_t p = 0; p < player_bodies_.size(); ++p) read(player_bodies_[p], players_[p]);
  read(ball_body_, ball_);
}

}  // namespace game::keepaway
