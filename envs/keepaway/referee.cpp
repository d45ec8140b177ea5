#include "envs/keepaway/referee.h"

#include "envs/keepaway/server_constants.h"

namespace game::keepaway {

const char* episode_end_name(EpisodeEnd end) {
  switch (end) {
    case EpisodeEnd::None:
      return "none";
    case EpisodeEnd::BallOut:
      return "ball_out";
    case EpisodeEnd::Taken:
      return "taken";
    case EpisodeEnd::TimeLimit:
      return "time_limit";
  }
  return "?";
}

EpisodeEnd Referee::judge(const KeepawayWorld& world) {
  if (!world.inside_field(world.ball().position)) return EpisodeEnd::BallOut;
  if (taker_cycles_ >= kTakerPossessionCycles) return EpisodeEnd::Taken;
  bool keeper_in_range = false, taker_in_range = false;
  for (int id = 0; id < world.num_players(); ++id) {
    if (!world.ball_kickable_by(id)) continue;
    (world.is_keeper(id) ? keeper_in_range : taker_in_range) = true;
  }
  if (taker_in_range)
    ++taker_cycles_;
  else if (keeper_in_range)
    taker_cycles_ = 0;
  return EpisodeEnd::None;
}

}  // namespace game::keepaway
