#pragma once
// Whether a learning curve (steps per episode, mean over trials) keeps improving: its means over
// consecutive blocks of `block` episodes (windows that do not overlap) within the first
// `episodes`. It falls when its last block is below its first and no block is above the first;
// a transfer agent that unlearns what it was given rises after a good start.

#include <cstddef>
#include <vector>

namespace game {

struct CurveShape {
  std::size_t episodes = 0;  // covered (a multiple of block)
  std::size_t block = 0;
  std::vector<double> blocks;  // block means
  double first = 0, last = 0, worst = 0;
  std::size_t worst_block = 0;  // 0-based, the first of equals
  bool falls = false;
};

// Throws InputError if block is 0 or the curve is shorter than one block of the first
// `episodes` (episodes is rounded down to whole blocks and capped at the curve's length).
CurveShape curve_shape(const std::vector<double>& curve, std::size_t block, std::size_t episodes);

}  // namespace game
