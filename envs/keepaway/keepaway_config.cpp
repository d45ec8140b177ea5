#include "envs/keepaway/keepaway_config.h"

#include <cmath>
#include <regex>

#include <fmt/format.h>

#include "util/errors.h"

namespace game::keepaway {

void KeepawayConfig::validate() const {
  if (takers < kMinTakers || keepers <= takers || keepers > kMaxKeepers)
    throw InputError(
        fmt::format("keepaway: need {} <= takers < keepers <= {}, got {} keepers and {} takers", kMinTakers, kMaxKeepers, keepers, takers));
  if (!(field_size >= kMinFieldSize && field_size <= kMaxFieldSize))
    throw InputError(fmt::format("keepaway: field size must be in [{}, {}] m, got {}", kMinFieldSize, kMaxFieldSize, field_size));
  // Finite and bounded: the cap becomes a cycle count (a long), which inf or 1e300 would overflow.
  if (!(max_episode_seconds > 0 && max_episode_seconds <= kMaxEpisodeSeconds))
    throw InputError(fmt::format("keepaway: max_episode_seconds must be in (0, {:g}], got {}", kMaxEpisodeSeconds, max_episode_seconds));
}

std::string KeepawayConfig::name() const {
  std::string base = fmt::format("keepaway-{}v{}", keepers, takers);
  if (field_size == kDefaultFieldSize) return base;
  return fmt::format("{}-{:g}x{:g}", base, field_size, field_size);
}

bool is_keepaway_name(const std::string& name) { return name.rfind("keepaway-", 0) == 0; }

KeepawayConfig parse_keepaway_name(const std::string& name) {
  // Field sizes with at most two decimals: every file names its task by config.name(), which
  // must give back the same field ({:g} keeps six digits: 12.3456789 made files that named
  // another task than their bounds').
  static const std::regex pattern(R"(keepaway-(\d{1,2})v(\d{1,2})(?:-(\d{1,3}(?:\.\d{1,2})?)x(\d{1,3}(?:\.\d{1,2})?))?)");
  std::smatch m;
  if (!std::regex_match(name, m, pattern))
    throw InputError(
        fmt::format("unknown environment '{}' (Keepaway tasks are named keepaway-NvM or keepaway-NvM-LxL, e.g. "
                    "keepaway-3v2, keepaway-3v2-20x20, keepaway-3v2-12.5x12.5: a field of at most two decimals)",
                    name));
  KeepawayConfig config;
  config.keepers = std::stoi(m[1].str());
  config.takers = std::stoi(m[2].str());
  if (m[3].matched) {
    const double width = std::stod(m[3].str()), height = std::stod(m[4].str());
    if (width != height) throw InputError(fmt::format("{}: the field must be square, got {} x {} m", name, m[3].str(), m[4].str()));
    config.field_size = width;
  }
  try {
    config.validate();
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", name, e.what()));
  }
  return config;
}

}  // namespace game::keepaway
