// `game data collect` and `game data info`: transition datasets.

#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "data/collect.h"
#include "data/dataset_file.h"
#include "envs/registry.h"
#include "game/cli.h"
#include "game/progress.h"
#include "rl/agent_file.h"
#include "rl/episode_runner.h"
#include "rl/learning_defaults.h"
#include "rl/task_json.h"
#include "util/errors.h"
#include "util/random.h"

namespace game::cli {

namespace {

struct CollectOptions {
  std::string env;
  int episodes = 50;
  std::string agent;
  bool train = false;
  bool random = false;
  std::string save_agent;
  int max_steps = 5000;
  std::string out;
};

nlohmann::json dataset_summary(const TransitionDataset& data) {
  nlohmann::json per_action = nlohmann::json::object();
  const auto counts = data.action_counts();
  for (std::size_t a = 0; a < counts.size(); ++a) per_action[data.task.actions[a]] = counts[a];
  long terminal = 0;
  for (auto t : data.terminated) terminal += t;
  return {{"env", data.task.name},           {"collection", data.collection}, {"episodes", data.episodes}, {"seed", data.seed},
          {"tuples", data.size()},           {"terminal_tuples", terminal},  {"tuples_per_action", per_action}};
}

void run_collect(const CollectOptions& o, const GlobalOptions& global) {
  if ((o.train ? 1 : 0) + (o.random ? 1 : 0) + (o.agent.empty() ? 0 : 1) != 1)
    throw InputError("give exactly one of --random, --train, --agent FILE");
  if (o.episodes < 1) throw InputError(fmt::format("--episodes must be >= 1, got {}", o.episodes));
  if (!o.save_agent.empty() && !o.train) throw InputError("--save-agent needs --train");
  std::unique_ptr<Environment> env;
  std::unique_ptr<SarsaLambda> agent;
  if (!o.agent.empty()) {
    LoadedAgent loaded = load_agent(o.agent, derive_seed(global.seed, kAgentStream));
    if (!o.env.empty() && o.env != loaded.info.task.name)
      throw InputError(fmt::format("{}: the agent was trained on '{}', not on --env '{}'", o.agent, loaded.info.task.name, o.env));
    env = make_environment(loaded.info.task.name, {o.max_steps});
    if (env->spec() != loaded.info.task) throw InputError(fmt::format("{}: the agent's task metadata does not match '{}'", o.agent, loaded.info.task.name));
    agent = std::move(loaded.agent);
    agent->set_learning(false);
  } else {
    if (o.env.empty()) throw InputError("--env is required with --random or --train");
    env = make_environment(o.env, {o.max_steps});
    if (o.train) {
      const auto d = learning_defaults(env->spec());
      agent = std::make_unique<SarsaLambda>(std::shared_ptr<const TileCoder>(make_tile_coder(d.tile_coding)), env->num_actions(), d.sarsa,
                                            derive_seed(global.seed, kAgentStream));
    }
  }
  Progress progress("data collect " + env->spec().name);
  long tuples = 0;
  const auto on_episode = [&](int i, int steps) {
    tuples += steps;
    progress.update([&] { return fmt::format("episode {}/{}  {} tuples  {:.1f}s", i + 1, o.episodes, tuples, progress.elapsed_seconds()); });
  };
  const TransitionDataset data =
      agent ? collect_with_agent(*env, *agent, o.episodes, global.seed, on_episode) : collect_random(*env, o.episodes, global.seed, on_episode);
  progress.finish(fmt::format("{} episodes, {} tuples, {:.2f}s", o.episodes, data.size(), progress.elapsed_seconds()));
  save_dataset(o.out, data);
  if (!o.save_agent.empty()) save_agent(o.save_agent, *agent, {env->spec(), global.seed, o.episodes});
  nlohmann::json summary = dataset_summary(data);
  summary["out"] = o.out;
  if (!o.save_agent.empty()) summary["agent"] = o.save_agent;
  std::cout << summary.dump(2) << std::endl;
}

}  // namespace

void register_data_commands(CLI::App& app, const GlobalOptions& global, CommandTable& table) {
  auto* data = app.add_subcommand("data", "Record and inspect transition datasets (D_source, D_target)");
  data->require_subcommand(1);

  auto o = std::make_shared<CollectOptions>();
  auto* collect = data->add_subcommand("collect", "Record (s, a, r, s', terminated) tuples in raw units to a torch.load-able file");
  collect->add_option("--env", o->env, "Environment name (implied by --agent)");
  collect->add_option("--episodes", o->episodes, "Episodes to record")->capture_default_str();
  collect->add_flag("--random", o->random, "Uniformly random actions (the paper's target exploration)");
  collect->add_flag("--train", o->train, "Learn with Sarsa(lambda) at the task's defaults while recording (the paper's source data)");
  collect->add_option("--agent", o->agent, "Replay this saved agent, learning off");
  collect->add_option("--save-agent", o->save_agent, "With --train: also save the trained agent here");
  collect->add_option("--max-steps", o->max_steps, "Episode cap")->capture_default_str();
  collect->add_option("--out", o->out, "Dataset file to write (.pt)")->required();
  table.add(collect, [o, &global] { run_collect(*o, global); });

  auto path = std::make_shared<std::string>();
  auto* info = data->add_subcommand("info", "Print a dataset's metadata and counts as JSON");
  info->add_option("file", *path, "Dataset file")->required();
  table.add(info, [path] {
    const TransitionDataset data = load_dataset(*path);
    nlohmann::json summary = dataset_summary(data);
    summary["task"] = task_to_json(data.task);
    std::cout << summary.dump(2) << std::endl;
  });
}

}  // namespace game::cli
