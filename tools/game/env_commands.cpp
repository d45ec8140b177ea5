// `game env info` and `game env rollout`.

#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <sstream>

#include "envs/registry.h"
#include "game/cli.h"
#include "game/decider_commands.h"
#include "rl/task_json.h"
#include "util/comma_list.h"
#include "util/errors.h"
#include "util/random.h"
#include "util/seed_streams.h"

namespace game::cli {

namespace {

struct RolloutOptions {
  std::string env;
  std::string start;
  std::string actions;
  std::string policy;
  int steps = -1;
  int max_steps = 5000;
  // Tasks of several deciders (SMDPs) only.
  std::string agent;
  int episodes = 100;
  double epsilon = 0.0;
  std::string trace;
};

// An SMDP task runs whole episodes of a policy (decider_commands.h).
void run_smdp_rollout(const RolloutOptions& o, CLI::App& command, const GlobalOptions& global) {
  for (const char* mdp_only : {"--start", "--actions", "--steps", "--max-steps"})
    if (command.count(mdp_only) > 0) throw InputError(fmt::format("{} is for MDP tasks; {} runs whole episodes", mdp_only, o.env));
  run_decider_rollout({o.env, o.policy, o.agent, o.episodes, o.epsilon, o.trace}, global);
}

// Actions given by index or by name ("Right", "North").
std::vector<int> parse_actions(const std::string& text, const TaskSpec& task) {
  std::vector<int> actions;
  for (const std::string& item : split_comma_list(text)) {
    int index = task.action_index(item);
    if (index < 0) {
      char* end = nullptr;
      const long value = std::strtol(item.c_str(), &end, 10);
      if (item.empty() || *end != '\0') throw InputError(fmt::format("--actions: '{}' is neither an action of {} nor an index", item, task.name));
      if (value < 0 || value >= task.num_actions())
        throw InputError(fmt::format("--actions: action {} out of range 0..{} for {}", value, task.num_actions() - 1, task.name));
      index = static_cast<int>(value);
    }
    actions.push_back(index);
  }
  return actions;
}

void write_row(std::ostream& out, int step, const std::vector<double>& state, const std::string& action, const std::string& reward, bool terminated,
               bool truncated) {
  out << step;
  for (double value : state) out << ',' << fmt::format("{:.17g}", value);
  out << ',' << action << ',' << reward << ',' << (terminated ? 1 : 0) << ',' << (truncated ? 1 : 0) << '\n';
}

// "mc2d, mc3d: random; keepaway-NvM, keepaway-NvM-LxL: handcoded, random, hold".
std::string fixed_policies_help() {
  std::vector<std::string> parts;
  for (const TaskFamily* family : task_families())
    parts.push_back(fmt::format("{}: {}", fmt::join(family->help_names(), ", "), fmt::join(family->fixed_policies(), ", ")));
  return fmt::format("{}", fmt::join(parts, "; "));
}

// The task as JSON, with what its family says of how it runs (an MDP in steps, an SMDP in
// simulated seconds, ...).
nlohmann::json task_info_json(const std::string& name) {
  nlohmann::json j = task_to_json(task_spec(name));
  j.update(task_family(name).info(name));
  return j;
}

void run_rollout(const RolloutOptions& o, CLI::App& command, const GlobalOptions& global) {
  if (is_smdp_task(o.env)) return run_smdp_rollout(o, command, global);
  for (const char* smdp_only : {"--agent", "--episodes", "--epsilon", "--trace"})
    if (command.count(smdp_only) > 0) throw InputError(fmt::format("{} is for SMDP tasks", smdp_only));
  if (!o.actions.empty() && !o.policy.empty()) throw InputError("--actions and --policy exclude each other");
  if (!o.policy.empty() && o.policy != "random") throw InputError(fmt::format("--policy: unknown policy '{}' (known: random)", o.policy));
  if (o.max_steps < 1) throw InputError(fmt::format("--max-steps must be >= 1, got {}", o.max_steps));
  if (command.count("--steps") > 0 && o.steps < 0) throw InputError(fmt::format("--steps must be >= 0, got {}", o.steps));  // -1 is "unset"
  auto env = make_environment(o.env, {o.max_steps});
  const TaskSpec& task = env->spec();
  const std::vector<int> scripted = o.actions.empty() ? std::vector<int>{} : parse_actions(o.actions, task);

  std::vector<double> state = o.start.empty() ? env->reset(global.seed) : env->reset_to(parse_number_list(o.start, "--start"));
  Rng policy_rng(derive_seed(global.seed, seed_streams::kRolloutPolicy));

  std::string csv = "step";
  for (const auto& v : task.state_variables) csv += "," + v.name;
  csv += ",action,reward,terminated,truncated\n";
  std::ostringstream out;
  out << csv;
  write_row(out, 0, state, "", "", false, false);

  const long limit = o.steps >= 0 ? o.steps : (scripted.empty() ? static_cast<long>(o.max_steps) : static_cast<long>(scripted.size()));
  StepResult result;
  for (long t = 0; t < limit; ++t) {
    if (!scripted.empty() && t >= static_cast<long>(scripted.size())) break;
    const int action =
        scripted.empty() ? static_cast<int>(policy_rng.below(static_cast<std::uint64_t>(task.num_actions()))) : scripted[static_cast<std::size_t>(t)];
    env->step_into(action, result);
    write_row(out, static_cast<int>(t + 1), result.observation, std::to_string(action), fmt::format("{:.17g}", result.reward), result.terminated,
              result.truncated);
    if (result.terminated || result.truncated) break;
  }
  std::cout << out.str() << std::flush;
}

}  // namespace

void register_env_commands(CLI::App& app, const GlobalOptions& global, CommandTable& table) {
  auto* env = app.add_subcommand("env", "Inspect and step environments");
  env->require_subcommand(1);

  auto info_env = std::make_shared<std::string>();
  auto* info = env->add_subcommand("info", "Print a task's state variables (with bounds) and actions as JSON");
  info->add_option("--env", *info_env, "Environment name: " + fmt::format("{}", fmt::join(environment_names(), ", ")))->required();
  table.add(info, [info_env] { std::cout << task_info_json(*info_env).dump(2) << std::endl; });

  auto options = std::make_shared<RolloutOptions>();
  auto* rollout = env->add_subcommand("rollout",
                                      "MDP tasks: run one episode and write it as CSV on stdout (%.17g values). SMDP tasks: run "
                                      "--episodes episodes and print JSON of episode seconds");
  rollout->add_option("--env", options->env, "Environment name")->required();
  rollout->add_option("--start", options->start, "Start state, comma-separated raw values (default: the env's start distribution, from --seed)");
  rollout->add_option("--actions", options->actions, "Actions to take, by index or name, comma-separated; stops at the end of the list");
  rollout->add_option("--policy", options->policy, "The family's fixed policy: " + fixed_policies_help() + " (the first is the default)");
  rollout->add_option("--agent", options->agent, "SMDP tasks: deciders from this agent file (`game agent train --out`), greedy");
  rollout->add_option("--episodes", options->episodes, "SMDP tasks: episodes to run")->capture_default_str();
  rollout->add_option("--epsilon", options->epsilon, "SMDP tasks with --agent: exploration rate")->capture_default_str();
  rollout->add_option("--trace", options->trace, "SMDP tasks whose family writes traces: every base step as JSON lines here (envs/<family>/)");
  rollout->add_option("--steps", options->steps, "Stop after this many steps (default: at termination or the episode cap)");
  rollout->add_option("--max-steps", options->max_steps, "Episode cap: the step at which the episode is truncated")->capture_default_str();
  table.add(rollout, [options, rollout, &global] { run_rollout(*options, *rollout, global); });
}

}  // namespace game::cli
