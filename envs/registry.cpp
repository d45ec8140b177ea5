#include "envs/registry.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "envs/mountain_car.h"
#include "util/errors.h"

namespace game {

std::vector<std::string> environment_names() { return {"mc2d", "mc3d"}; }

std::unique_ptr<Environment> make_environment(const std::string& name, const EnvironmentOptions& options) {
  if (name == "mc2d" || name == "mc3d") {
    auto config = name == "mc2d" ? MountainCarConfig::mc2d() : MountainCarConfig::mc3d();
    config.max_steps = options.max_steps;
    return std::make_unique<MountainCar>(config);
  }
  throw InputError(fmt::format("unknown environment '{}' (known: {})", name, fmt::join(environment_names(), ", ")));
}

}  // namespace game
