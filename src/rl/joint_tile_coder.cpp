#include "rl/joint_tile_coder.h"

#include <limits>

#include <fmt/format.h>

#include "util/errors.h"
#include "util/random.h"

namespace game {

JointTileCoder::JointTileCoder(const TileCodingSpec& spec) : TileCoder(spec) {
  strides_.resize(spec_.tiles.size());
  for (std::size_t j = spec_.tiles.size(); j-- > 0;) {
    strides_[j] = tiles_per_tiling_;
    tiles_per_tiling_ *= static_cast<std::size_t>(spec_.tiles[j]) + 1;
    if (tiles_per_tiling_ > (std::size_t{1} << 40)) throw InputError("tile coding: the joint grid is too large; use table_size to hash it");
  }
  num_features_ = hashed() ? spec_.table_size : tiles_per_tiling_ * static_cast<std::size_t>(spec_.tilings);
  if (num_features_ > std::numeric_limits<FeatureIndex>::max())
    throw InputError(fmt::format("tile coding: {} features per action exceed the 32-bit index; use a smaller table_size", num_features_));
}

void JointTileCoder::active_features(const double* scaled, FeatureIndex* out) const {
  const int n = spec_.tilings;
  const int d = spec_.num_variables();
  for (int t = 0; t < n; ++t) {
    std::size_t tile = 0;
    for (int j = 0; j < d; ++j) tile += static_cast<std::size_t>(tile_coordinate(scaled[j], spec_.tiles[j], n, t, j)) * strides_[j];
    if (hashed()) {
      std::uint64_t key = static_cast<std::uint64_t>(tile) * 1024u + static_cast<std::uint64_t>(t);
      out[t] = static_cast<FeatureIndex>(splitmix64(key) % spec_.table_size);
    } else {
      out[t] = static_cast<FeatureIndex>(static_cast<std::size_t>(t) * tiles_per_tiling_ + tile);
    }
  }
}

}  // namespace game
