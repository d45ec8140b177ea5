#pragma once
// Tile coding (CMAC) over state variables already scaled to [0, 1] by the task's bounds.
// A tile coder turns a state into a fixed number of active binary features; a linear learner
// keeps one weight per (action, feature). Two layouts exist (see TileCodingSpec):
//   - joint: every tiling covers all variables at once (Sutton's tiles3, for Mountain Car);
//   - per-variable: every tiling covers one variable (Stone et al.'s Keepaway learner), so
//     every weight can say which (action, variable, tiling, tile) it belongs to.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace game {

using FeatureIndex = std::uint32_t;

struct TileCodingSpec {
  enum class Layout { Joint, PerVariable };

  Layout layout = Layout::Joint;
  int tilings = 8;
  // Tiles across the [0, 1] range of each variable (one entry per variable).
  std::vector<int> tiles;
  // Joint layout only: 0 = dense indexing, one weight per tile and no collisions; otherwise
  // tiles are hashed into this many weights per action (see JointTileCoder for collisions).
  std::size_t table_size = 0;

  int num_variables() const { return static_cast<int>(tiles.size()); }
  // Throws InputError naming the first bad field.
  void validate() const;
  bool operator==(const TileCodingSpec& other) const {
    return layout == other.layout && tilings == other.tilings && tiles == other.tiles && table_size == other.table_size;
  }
};

const char* layout_name(TileCodingSpec::Layout layout);
// Parses "joint" or "per-variable"; throws InputError otherwise.
TileCodingSpec::Layout parse_layout(const std::string& name);

class TileCoder {
 public:
  virtual ~TileCoder() = default;

  const TileCodingSpec& spec() const { return spec_; }
  int num_variables() const { return spec_.num_variables(); }
  // Distinct features (weights per action).
  virtual std::size_t num_features() const = 0;
  // Features active for any state: the same count for every state.
  virtual int num_active() const = 0;
  // Writes num_active() feature indices for `scaled` (num_variables() values; each is clamped
  // to [0, 1] first, so states on or past the bounds land in the edge tiles).
  virtual void active_features(const double* scaled, FeatureIndex* out) const = 0;

  std::vector<FeatureIndex> active_features(const std::vector<double>& scaled) const {
    std::vector<FeatureIndex> out(static_cast<std::size_t>(num_active()));
    active_features(scaled.data(), out.data());
    return out;
  }

 protected:
  explicit TileCoder(TileCodingSpec spec);
  TileCodingSpec spec_;
};

// Builds the coder the spec describes (validating it first).
std::unique_ptr<TileCoder> make_tile_coder(const TileCodingSpec& spec);

// Where the asymmetric tiles3 offsets put tile coordinates: in tiling t of n, coordinate i is
// displaced by t * (2i + 1) / n of a tile. We take the displacement modulo one tile, which
// relabels tiles but leaves every tiling's partition of the space exactly as tiles3 makes it;
// it keeps coordinates in 0..tiles so dense indices stay compact.
inline int tile_coordinate(double scaled, int tiles, int tilings, int tiling, int variable) {
  const double clamped = scaled < 0.0 ? 0.0 : (scaled > 1.0 ? 1.0 : scaled);
  const long quantized = static_cast<long>(clamped * tiles * tilings);  // floor: clamped >= 0
  const long displacement = (static_cast<long>(tiling) * (2 * variable + 1)) % tilings;
  return static_cast<int>((quantized + displacement) / tilings);
}

}  // namespace game
