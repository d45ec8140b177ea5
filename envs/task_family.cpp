#include "envs/task_family.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "util/errors.h"

namespace game {

std::unique_ptr<Environment> TaskFamily::environment(const std::string&, const EnvironmentOptions&) const { return nullptr; }

std::function<bool(const double*)> TaskFamily::terminal_test(const TaskSpec&) const { return {}; }

std::unique_ptr<DecisionPolicy> TaskFamily::fixed_policy(const std::string& name, DecisionProcess& process, std::uint64_t seed) const {
  if (name == "random") return std::make_unique<UniformRandomPolicy>(process.spec().num_actions(), seed);
  throw InputError(fmt::format("unknown policy '{}' for {} (known: {})", name, process.spec().name, fmt::join(fixed_policies(), ", ")));
}

std::unique_ptr<RolloutRecorder> TaskFamily::rollout_recorder(DecisionProcess& process, std::ostream* trace) const {
  if (trace) throw InputError(fmt::format("--trace: {} writes no traces", process.spec().name));
  return std::make_unique<RolloutRecorder>();
}

}  // namespace game
