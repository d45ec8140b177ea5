#include "rl/tile_coder.h"

#include <fmt/format.h>

#include "rl/joint_tile_coder.h"
#include "rl/per_variable_tile_coder.h"
#include "util/errors.h"

namespace game {

const char* layout_name(TileCodingSpec::Layout layout) { return layout == TileCodingSpec::Layout::Joint ? "joint" : "per-variable"; }

TileCodingSpec::Layout parse_layout(const std::string& name) {
  if (name == "joint") return TileCodingSpec::Layout::Joint;
  if (name == "per-variable") return TileCodingSpec::Layout::PerVariable;
  throw InputError(fmt::format("tile coding: layout must be 'joint' or 'per-variable', got '{}'", name));
}

void TileCodingSpec::validate() const {
  if (tilings < 1 || tilings > 1024) throw InputError(fmt::format("tile coding: tilings must be in 1..1024, got {}", tilings));
  if (tiles.empty()) throw InputError("tile coding: tiles must name at least one variable");
  for (std::size_t j = 0; j < tiles.size(); ++j)
    if (tiles[j] < 1 || tiles[j] > 4096) throw InputError(fmt::format("tile coding: tiles[{}] must be in 1..4096, got {}", j, tiles[j]));
  if (layout == Layout::PerVariable && table_size != 0) throw InputError("tile coding: table_size (hashing) applies to the joint layout only");
}

TileCoder::TileCoder(TileCodingSpec spec) : spec_(std::move(spec)) { spec_.validate(); }

std::unique_ptr<TileCoder> make_tile_coder(const TileCodingSpec& spec) {
  if (spec.layout == TileCodingSpec::Layout::Joint) return std::make_unique<JointTileCoder>(spec);
  return std::make_unique<PerVariableTileCoder>(spec);
}

}  // namespace game
