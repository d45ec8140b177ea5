#pragma once
// The Keepaway world on Box2D: N keepers and M takers (circles of the server's player size)
// and a ball on a square field, advanced in 100 ms cycles with the soccer server's rules of
// motion. Players have a facing and one body command per cycle: a dash accelerates along the
// facing, a turn turns it (slower the faster the player moves). Each cycle, per object:
// velocity += this cycle's acceleration (dash or kick), capped
// at the top speed; noise is added; position += velocity (Box2D integrates and resolves
// player-player collisions); then velocity *= decay. Box2D sees 2 m length units and seconds
// (world.cpp says why); everything here is in metres and metres per cycle.
//
// Players collide with each other; the ball collides with nobody. The server's ball bounces
// off bodies, which makes a kick through the kicker's own body fail; its keepers avoid that
// with multi-cycle kicks we do not model, so we let the ball pass (as over a foot) and leave
// taking it to the kicks and the referee's possession rule.
//
// Player ids: keepers 0..N-1, takers N..N+M-1.

#include <memory>
#include <vector>

#include "envs/keepaway/geometry.h"
#include "envs/keepaway/server_constants.h"
#include "envs/keepaway/keepaway_config.h"
#include "util/random.h"

class b2World;
class b2Body;

namespace game::keepaway {

struct BodyState {
  Point position;      // m
  Point velocity;      // m/cycle, after the last cycle's decay
  double facing = 0;   // radians (players): the direction a dash accelerates in
};

class KeepawayWorld {
 public:
  explicit KeepawayWorld(const KeepawayConfig& config);
  ~KeepawayWorld();
  KeepawayWorld(const KeepawayWorld&) = delete;
  KeepawayWorld& operator=(const KeepawayWorld&) = delete;

  const KeepawayConfig& config() const { return config_; }
  int num_keepers() const { return config_.keepers; }
  int num_takers() const { return config_.takers; }
  int num_players() const { return config_.keepers + config_.takers; }
  int taker_id(int j) const { return config_.keepers + j; }
  bool is_keeper(int player) const { return player < config_.keepers; }
  double field_size() const { return config_.field_size; }
  Point centre() const { return {config_.field_size / 2, config_.field_size / 2}; }
  // Whether `p` lies in the field, at least `margin` metres in from its edges.
  bool inside_field(Point p, double margin = 0.0) const {
    return p.x >= margin && p.y >= margin && p.x <= config_.field_size - margin && p.y <= config_.field_size - margin;
  }

  // Puts every object at rest at the given places (keepers first, then takers), every player
  // facing the ball.
  void place(const std::vector<Point>& players, Point ball);

  const BodyState& player(int id) const { return players_[static_cast<std::size_t>(id)]; }
  const BodyState& ball() const { return ball_; }
  long cycle() const { return cycle_; }

  bool ball_kickable_by(int id) const { return distance(player(id).position, ball_.position) <= kKickableDistance; }

  // Commands for the coming cycle. A dash of `power` in [-1, 1] accelerates the player by
  // power x kPlayerAccelMax along its facing; a turn asks for `moment` radians (within +-pi)
  // and turns by moment / (1 + kInertiaMoment x speed). A player does one of the two per
  // cycle: the later command replaces the earlier. A kick asks for a ball velocity: it changes the ball's velocity toward
  // it by at most the kick's power, and does nothing when the ball is not kickable. Kicks of
  // several players in one cycle apply in turn, in a random order (as the server runs players'
  // commands), each against the velocity the earlier ones left, so opposite kicks cannot add
  // up to fling the ball: the last kicker has its way, within its power.
  void dash(int id, double power);
  void turn(int id, double moment);
  // The most a turn turns `id` this cycle (radians).
  double max_turn(int id) const;
  void kick(int id, Point wanted_ball_velocity);
  // The most a kick by `id` can change the ball's velocity now (m/cycle); 0 when not kickable.
  double kick_power(int id) const;

  // Advances one cycle; `rng` draws the movement noise (when the config has noise).
  void step(Rng& rng);

 private:
  void sync_from_box2d();
  void apply_kicks(Rng& rng);

  struct Kick {
    int player;
    Point wanted;
  };

  KeepawayConfig config_;
  std::unique_ptr<b2World> world_;
  std::vector<b2Body*> player_bodies_;
  b2Body* ball_body_ = nullptr;
  std::vector<BodyState> players_;
  BodyState ball_;
  std::vector<Point> player_accel_;
  std::vector<double> player_turn_;
  Point ball_accel_;
  std::vector<Kick> kicks_;
  long cycle_ = 0;
};

// Velocity plus the server's noise: each component gets U(-r, r) * |v|.
Point add_noise(Point velocity, double r, Rng& rng);

}  // namespace game::keepaway
