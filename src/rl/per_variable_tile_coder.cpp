#include "rl/per_variable_tile_coder.h"

#include <algorithm>

#include <fmt/format.h>

#include "util/errors.h"

namespace game {

PerVariableTileCoder::PerVariableTileCoder(const TileCodingSpec& spec) : TileCoder(spec) {
  for (int j = 0; j < num_variables(); ++j) {
    variable_offsets_.push_back(num_features_);
    num_features_ += static_cast<std::size_t>(spec_.tilings) * static_cast<std::size_t>(tiles_in_tiling(j));
  }
}

void PerVariableTileCoder::active_features(const double* scaled, FeatureIndex* out) const {
  const int n = spec_.tilings;
  for (int j = 0; j < num_variables(); ++j) {
    const int tiles = spec_.tiles[static_cast<std::size_t>(j)];
    const std::size_t base = variable_offsets_[static_cast<std::size_t>(j)];
    for (int t = 0; t < n; ++t) {
      // variable 0 of tile_coordinate's offset formula gives the 1-D displacement t / n.
      const int tile = tile_coordinate(scaled[j], tiles, n, t, 0);
      *out++ = static_cast<FeatureIndex>(base + static_cast<std::size_t>(t) * static_cast<std::size_t>(tiles + 1) + static_cast<std::size_t>(tile));
    }
  }
}

FeatureIndex PerVariableTileCoder::feature(const TileAddress& a) const {
  if (a.variable < 0 || a.variable >= num_variables() || a.tiling < 0 || a.tiling >= spec_.tilings || a.tile < 0 ||
      a.tile >= tiles_in_tiling(a.variable))
    throw InputError(fmt::format("tile address (variable {}, tiling {}, tile {}) is out of range", a.variable, a.tiling, a.tile));
  return static_cast<FeatureIndex>(variable_offsets_[static_cast<std::size_t>(a.variable)] +
                                   static_cast<std::size_t>(a.tiling) * static_cast<std::size_t>(tiles_in_tiling(a.variable)) +
                                   static_cast<std::size_t>(a.tile));
}

TileAddress PerVariableTileCoder::address(FeatureIndex feature) const {
  if (feature >= num_features_) throw InputError(fmt::format("feature {} is out of range (0..{})", feature, num_features_ - 1));
  const auto next = std::upper_bound(variable_offsets_.begin(), variable_offsets_.end(), static_cast<std::size_t>(feature));
  const int variable = static_cast<int>(next - variable_offsets_.begin()) - 1;
  const std::size_t within = feature - variable_offsets_[static_cast<std::size_t>(variable)];
  const auto per_tiling = static_cast<std::size_t>(tiles_in_tiling(variable));
  return {variable, static_cast<int>(within / per_tiling), static_cast<int>(within % per_tiling)};
}

std::pair<double, double> PerVariableTileCoder::tile_interval(const TileAddress& a) const {
  // Tile c of tiling t holds s with c*n <= floor(s*tiles*n) + t < (c+1)*n.
  const double n = spec_.tilings;
  const double tiles = spec_.tiles[static_cast<std::size_t>(a.variable)];
  return {(a.tile - a.tiling / n) / tiles, (a.tile + 1 - a.tiling / n) / tiles};
}

}  // namespace game
