#pragma once
// One-dimensional tilings, `tilings` per variable (the Keepaway learner of Stone, Sutton and
// Kuhlmann 2005): variable j has `tilings` 1-D tilings of tiles_j tiles across [0, 1], tiling t
// displaced by t / tilings of a tile (the 1-D case of the tiles3 offsets). Active features:
// one per (variable, tiling). Indices are dense and collision-free, and every feature says
// which (variable, tiling, tile) it is, so weights can be carried between tasks tile by tile
// at the same scaled position (CMAC weight transfer).

#include "rl/tile_coder.h"

namespace game {

struct TileAddress {
  int variable = 0;
  int tiling = 0;
  int tile = 0;
  bool operator==(const TileAddress& o) const { return variable == o.variable && tiling == o.tiling && tile == o.tile; }
};

class PerVariableTileCoder final : public TileCoder {
 public:
  explicit PerVariableTileCoder(const TileCodingSpec& spec);

  std::size_t num_features() const override { return num_features_; }
  int num_active() const override { return spec_.tilings * num_variables(); }
  void active_features(const double* scaled, FeatureIndex* out) const override;
  using TileCoder::active_features;

  // Tiles (coordinates 0..tiles_j) in one tiling of variable j.
  int tiles_in_tiling(int variable) const { return spec_.tiles[static_cast<std::size_t>(variable)] + 1; }
  FeatureIndex feature(const TileAddress& address) const;
  TileAddress address(FeatureIndex feature) const;
  // The scaled interval [low, high) that a tile covers (it may reach past [0, 1] at the edges).
  std::pair<double, double> tile_interval(const TileAddress& address) const;

 private:
  std::vector<std::size_t> variable_offsets_;  // first feature of each variable
  std::size_t num_features_ = 0;
};

}  // namespace game
