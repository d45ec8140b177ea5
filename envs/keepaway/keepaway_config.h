#pragma once
// What a Keepaway task is: N keepers against M takers on a square field. Tasks are named
// "keepaway-NvM" (25 x 25 m, the transfer studies' field) or "keepaway-NvM-LxL" for another
// square field ("keepaway-3v2-20x20", the field of Stone, Sutton & Kuhlmann 2005).

#include <optional>
#include <string>

namespace game::keepaway {

struct KeepawayConfig {
  int keepers = 3;
  int takers = 2;
  double field_size = 25.0;  // m, side of the square region
  bool noise = true;         // the server's movement noise (kBallRand, kPlayerRand)
  // A safety cap: an episode longer than this is cut off (reported as truncated).
  double max_episode_seconds = 600.0;

  static constexpr int kMinTakers = 2;
  static constexpr int kMaxKeepers = 7;
  static constexpr double kMinFieldSize = 10.0;  // m
  static constexpr double kMaxFieldSize = 60.0;  // m
  static constexpr double kDefaultFieldSize = 25.0;
  static constexpr double kMaxEpisodeSeconds = 1e9;  // about 32 years of simulated play

  // Throws InputError naming the field and value at fault.
  void validate() const;
  // "keepaway-3v2", or "keepaway-3v2-20x20" off the default field.
  std::string name() const;
};

bool is_keepaway_name(const std::string& name);
// Parses a task name; throws InputError for a malformed name or sizes out of range.
KeepawayConfig parse_keepaway_name(const std::string& name);

}  // namespace game::keepaway
