#include "stats/curve_shape.h"

#include <algorithm>

#include <fmt/format.h>

#include "util/errors.h"

namespace game {

CurveShape curve_shape(const std::vector<double>& curve, std::size_t block, std::size_t episodes) {
  episodes = std::min(episodes, curve.size());
  if (block == 0 || episodes < block)
    throw InputError(fmt::format("curve shape: need block >= 1 and at least one block of episodes (block {}, {} episodes)", block, episodes));
  CurveShape shape;
  shape.block = block;
  shape.episodes = episodes / block * block;
  for (std::size_t start = 0; start < shape.episodes; start += block) {
    double sum = 0;
    for (std::size_t i = start; i < start + block; ++i) sum += curve[i];
    shape.blocks.push_back(sum / static_cast<double>(block));
  }
  shape.first = shape.blocks.front();
  shape.last = shape.blocks.back();
  shape.worst_block = static_cast<std::size_t>(std::max_element(shape.blocks.begin(), shape.blocks.end()) - shape.blocks.begin());
  shape.worst = shape.blocks[shape.worst_block];
  shape.falls = shape.last < shape.first && shape.worst <= shape.first;
  return shape;
}

}  // namespace game
