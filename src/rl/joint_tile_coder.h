#pragma once
// tiles3-style tile coding: `tilings` grids over all variables together, each displaced by the
// asymmetric offsets of tile_coordinate(). One active feature per tiling.
//
// Indexing. Each tiling has prod_j (tiles_j + 1) tiles (the offset adds one coordinate per
// variable). With table_size == 0 (dense) the index is tiling * tiles_per_tiling + the
// row-major tile number: no two tiles ever share a weight. With table_size > 0, the tiling and
// coordinates are hashed (splitmix64 over a packed key) modulo table_size, as tiles3 does with
// an integer size: distinct tiles may then share a weight. A tile collides with another with
// probability about (tiles in use) / table_size; collisions blur the value function like
// coarser generalisation and never cause an error. Choose dense unless memory forbids it.

#include "rl/tile_coder.h"

namespace game {

class JointTileCoder final : public TileCoder {
 public:
  explicit JointTileCoder(const TileCodingSpec& spec);

  std::size_t num_features() const override { return num_features_; }
  int num_active() const override { return spec_.tilings; }
  void active_features(const double* scaled, FeatureIndex* out) const override;
  using TileCoder::active_features;

  // Tiles in one tiling, before any hashing.
  std::size_t tiles_per_tiling() const { return tiles_per_tiling_; }
  bool hashed() const { return spec_.table_size != 0; }

 private:
  std::vector<std::size_t> strides_;  // row-major strides of the (tiles_j + 1) grid
  std::size_t tiles_per_tiling_ = 1;
  std::size_t num_features_ = 0;
};

}  // namespace game
