#pragma once
// The keepaway referee of rcssserver: an episode ends when the ball leaves the field, or when
// takers have been in kickable range of the ball for kTakerPossessionCycles cycles. The count
// goes up every cycle a taker is in range and is reset only by a cycle in which a keeper and
// no taker is in range. As rcssserver's KeepawayRef::analyse, the count is judged before the
// cycle's own possession is counted: the cycle after the count reaches 4 ends the episode
// (unless the ball left the field first).

#include "envs/keepaway/world.h"

namespace game::keepaway {

enum class EpisodeEnd { None, BallOut, Taken, TimeLimit };
const char* episode_end_name(EpisodeEnd end);

class Referee {
 public:
  void reset() { taker_cycles_ = 0; }
  // Judges the world after a cycle.
  EpisodeEnd judge(const KeepawayWorld& world);
  int taker_cycles() const { return taker_cycles_; }

 private:
  int taker_cycles_ = 0;
};

}  // namespace game::keepaway
