#include "envs/registry.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "util/errors.h"

namespace game {

namespace {

std::vector<std::unique_ptr<TaskFamily>>& families() {
  static std::vector<std::unique_ptr<TaskFamily>> all = make_task_families();
  return all;
}

}  // namespace

void register_task_family(std::unique_ptr<TaskFamily> family) {
  const auto [source, target] = family->example_pair();
  for (const std::string& name : {source, target})
    if (const TaskFamily* known = find_task_family(name))
      throw ProgrammingError(fmt::format("task family of '{}' registered twice (its name is already {}'s)", name, known->example_pair().first));
  families().push_back(std::move(family));
}

std::vector<const TaskFamily*> task_families() {
  std::vector<const TaskFamily*> all;
  for (const auto& family : families()) all.push_back(family.get());
  return all;
}

std::vector<std::string> environment_names() {
  std::vector<std::string> names;
  for (const auto& family : families())
    for (const std::string& name : family->help_names()) names.push_back(name);
  return names;
}

const TaskFamily* find_task_family(const std::string& name) {
  for (const auto& family : families())
    if (family->has(name)) return family.get();
  return nullptr;
}

const TaskFamily& task_family(const std::string& name) {
  if (const TaskFamily* family = find_task_family(name)) return *family;
  throw InputError(fmt::format("unknown environment '{}' (known: {})", name, fmt::join(environment_names(), ", ")));
}

bool is_smdp_task(const std::string& name) { return std::string(task_family(name).kind()) == "smdp"; }

TaskSpec task_spec(const std::string& name) { return task_family(name).spec(name); }

std::unique_ptr<Environment> make_environment(const std::string& name, const EnvironmentOptions& options) {
  const TaskFamily& family = task_family(name);
  if (auto env = family.environment(name, options)) return env;
  family.spec(name);  // a malformed name gets its own message
  throw InputError(fmt::format("{} is a {} with several deciders, without the single-agent step interface this command needs", name, family.kind()));
}

std::unique_ptr<DecisionProcess> make_decision_process(const std::string& name, const EnvironmentOptions& options) {
  return task_family(name).decision_process(name, options);
}

}  // namespace game
