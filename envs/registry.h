#pragma once
// Environments by name, as the CLI and config files spell them ("mc2d", "mc3d", ...).

#include <memory>
#include <string>
#include <vector>

#include "envs/environment.h"

namespace game {

struct EnvironmentOptions {
  int max_steps = 5000;  // episode cap for step-based tasks
};

// Throws InputError naming the unknown name and the known ones.
std::unique_ptr<Environment> make_environment(const std::string& name, const EnvironmentOptions& options = {});

std::vector<std::string> environment_names();

}  // namespace game
