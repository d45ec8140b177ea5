// `game data collect`, `game data import` and `game data info`: transition datasets.

#include <iostream>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "data/collect.h"
#include "data/dataset_file.h"
#include "data/npz_dataset.h"
#include "envs/registry.h"
#include "game/cli.h"
#include "game/file_options.h"
#include "game/decider_commands.h"
#include "game/progress.h"
#include "rl/agent_file.h"
#include "rl/episode_runner.h"
#include "rl/learning_defaults.h"
#include "rl/sarsa_deciders.h"
#include "rl/task_json.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/json_text.h"
#include "util/memory_budget.h"
#include "util/random.h"

namespace game::cli {

namespace {

struct CollectOptions {
  std::string env;
  std::optional<int> episodes;
  std::optional<double> hours;
  std::string agent;
  bool train = false;
  bool random = false;
  bool shared_weights = false;
  std::string transition = "cycle";
  std::string save_agent;
  int max_steps = 5000;
  std::string out;
};

constexpr int kDefaultEpisodes = 50;
constexpr double kDefaultTrainHours = 4.0;  // SMDP tasks: the paper's 3v2 source keepers

nlohmann::json dataset_summary(const TransitionDataset& data) {
  nlohmann::json per_action = nlohmann::json::object();
  const auto counts = data.action_counts();
  for (std::size_t a = 0; a < counts.size(); ++a) per_action[data.task.actions[a]] = counts[a];
  long terminal = 0;
  for (auto t : data.terminated) terminal += t;
  long steps = 0;
  for (auto d : data.durations) steps += d;
  return {{"env", data.task.name}, {"collection", data.collection}, {"transition", data.transition}, {"episodes", data.episodes},
          {"seed", data.seed},     {"tuples", data.size()},         {"terminal_tuples", terminal},   {"tuples_per_action", per_action},
          {"base_steps", steps}};
}

// The SMDP path, with random, learning or replayed deciders (any registered task runs through
// its decision process; the MDP learner keeps its step-based runner).
TransitionDataset collect_smdp(const std::string& env, const CollectOptions& o, const GlobalOptions& global, std::optional<LoadedAgent>& loaded,
                                   std::unique_ptr<SarsaDeciders>& deciders, const EpisodeProgress& on_episode) {
  auto process = make_decision_process(env);
  CollectionPlan plan{o.episodes.value_or(0), o.hours.value_or(0.0), global.seed, parse_transition_kind(o.transition), "random"};
  if (!o.episodes && !o.hours) {
    if (o.train)
      plan.simulated_hours = kDefaultTrainHours;
    else
      plan.episodes = kDefaultEpisodes;
  }
  std::unique_ptr<DecisionPolicy> random;
  DecisionPolicy* policy = nullptr;
  if (o.random) {
    random = std::make_unique<RandomDecisions>(process->spec().num_actions(), global.seed);
    policy = random.get();
  } else {
    if (o.train) {
      const auto d = learning_defaults(process->spec());
      deciders = std::make_unique<SarsaDeciders>(*process, d.tile_coding, d.sarsa, o.shared_weights, derive_seed(global.seed, kAgentStream));
      plan.collection = "train";
    } else {
      deciders = acting_deciders_from(std::move(*loaded), o.agent, *process, derive_seed(global.seed, kAgentStream), 0.0);
      plan.collection = "agent";
    }
    policy = deciders.get();
  }
  return collect(*process, *policy, plan, on_episode);
}

void run_collect(const CollectOptions& o, const GlobalOptions& global) {
  if ((o.train ? 1 : 0) + (o.random ? 1 : 0) + (o.agent.empty() ? 0 : 1) != 1)
    throw InputError("give exactly one of --random, --train, --agent FILE");
  if (o.episodes && *o.episodes < 1) throw InputError(fmt::format("--episodes must be >= 1, got {}", *o.episodes));
  if (o.hours) check_simulated_hours(*o.hours, "--hours");
  if (!o.save_agent.empty() && !o.train) throw InputError("--save-agent needs --train");
  check_file_options({{"--agent", o.agent}}, {{"--out", o.out}, {"--save-agent", o.save_agent}});
  std::string env_name = o.env;
  std::optional<LoadedAgent> loaded;
  if (!o.agent.empty()) {
    loaded = load_agent(o.agent, derive_seed(global.seed, kAgentStream));
    if (!o.env.empty() && o.env != loaded->info.task.name)
      throw InputError(fmt::format("{}: the agent was trained on '{}', not on --env '{}'", o.agent, loaded->info.task.name, o.env));
    env_name = loaded->info.task.name;
  }
  if (env_name.empty()) throw InputError("--env is required with --random or --train");
  const bool smdp = is_smdp_task(env_name);
  if (smdp && o.max_steps != 5000) throw InputError(fmt::format("--max-steps is for MDP tasks; {}'s episodes end as its family ends them", env_name));
  if (!smdp && (o.hours || o.shared_weights)) throw InputError("--hours and --shared-weights are for SMDP tasks");
  parse_transition_kind(o.transition);

  Progress progress("data collect " + env_name);
  const auto on_episode = [&](int i, long tuples) {
    progress.update([&] { return fmt::format("episode {}  {} tuples  {:.1f}s", i + 1, tuples, progress.elapsed_seconds()); });
  };
  TransitionDataset data;
  std::unique_ptr<SarsaDeciders> deciders;
  std::unique_ptr<SarsaLambda> agent;
  std::unique_ptr<Environment> env;
  if (smdp) {
    data = collect_smdp(env_name, o, global, loaded, deciders, on_episode);
  } else {
    env = make_environment(env_name, {o.max_steps});
    const int episodes = o.episodes.value_or(kDefaultEpisodes);
    // At most max_steps tuples an episode.
    refuse_beyond_memory(dataset_bytes_bound(static_cast<long double>(episodes) * o.max_steps, env->spec().num_state_variables()), "data collect",
                         fmt::format("up to {} episodes x {} steps of tuples", episodes, o.max_steps), "lower --episodes or --max-steps");
    if (loaded) {
      if (env->spec() != loaded->info.task)
        throw InputError(
            fmt::format("{}: the agent's task metadata does not match '{}' ({})", o.agent, env_name, loaded->info.task.difference(env->spec())));
      agent = std::move(loaded->agent);
      agent->set_learning(false);
    } else if (o.train) {
      const auto d = learning_defaults(env->spec());
      agent = std::make_unique<SarsaLambda>(std::shared_ptr<const TileCoder>(make_tile_coder(d.tile_coding)), env->num_actions(), d.sarsa,
                                            derive_seed(global.seed, kAgentStream));
    }
    data = agent ? collect_with_agent(*env, *agent, episodes, global.seed, on_episode) : collect_random(*env, episodes, global.seed, on_episode);
  }
  progress.finish(fmt::format("{} episodes, {} tuples, {:.2f}s", data.episodes, data.size(), progress.elapsed_seconds()));
  save_dataset(o.out, data);
  if (!o.save_agent.empty()) {
    if (deciders)
      save_agents(o.save_agent, deciders->weight_sets(), {data.task, global.seed, data.episodes});
    else
      save_agent(o.save_agent, *agent, {data.task, global.seed, data.episodes});
  }
  nlohmann::json summary = dataset_summary(data);
  summary["out"] = o.out;
  if (!o.save_agent.empty()) summary["agent"] = o.save_agent;
  std::cout << summary.dump(2) << std::endl;
}

struct ImportOptions {
  std::string task;
  std::string arrays;
  std::string out;
};

// A user's own transitions: the task as `game env info` prints one (a name no registered family
// knows is the user's own task), the arrays as numpy.savez writes them (data/npz_dataset.h).
void run_import(const ImportOptions& o) {
  check_file_options({{"--task", o.task}, {"--arrays", o.arrays}}, {{"--out", o.out}});
  const nlohmann::json task_json = read_json_file(o.task);
  TaskSpec task;
  try {
    task = task_from_json(task_json);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(
        fmt::format("{}: not a task ({}); a task is {{\"name\", \"state_variables\": [{{\"name\", \"low\", \"high\"}}, ...], \"actions\": [...]}}",
                    o.task, e.what()));
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", o.task, e.what()));
  }
  const TransitionDataset data = dataset_from_npz(task, read_file(o.arrays), o.arrays);
  save_dataset(o.out, data);
  nlohmann::json summary = dataset_summary(data);
  summary["out"] = o.out;
  std::cout << summary.dump(2) << std::endl;
}

}  // namespace

void register_data_commands(CLI::App& app, const GlobalOptions& global, CommandTable& table) {
  auto* data = app.add_subcommand("data", "Record and inspect transition datasets (D_source, D_target)");
  data->require_subcommand(1);

  auto o = std::make_shared<CollectOptions>();
  auto* collect = data->add_subcommand("collect", "Record (s, a, r, s', terminated) tuples in raw units to a torch.load-able file");
  collect->add_option("--env", o->env, "Environment name (implied by --agent): " + fmt::format("{}", fmt::join(environment_names(), ", ")));
  collect->add_option("--episodes", o->episodes, "Episodes to record (default 50; SMDP tasks with --train: --hours 4 instead)");
  collect->add_option("--hours", o->hours, "SMDP tasks: simulated hours to record (the paper's source deciders: 4)");
  collect
      ->add_option("--transition", o->transition,
                   "cycle: one tuple per base step a decider is in control (the authors' data miner); decision: from a decision "
                   "to that decider's next, with its duration (MDP tasks: the same)")
      ->capture_default_str();
  collect->add_flag("--shared-weights", o->shared_weights, "SMDP tasks with --train: all deciders one set of weights (default: every decider its own, as the paper)");
  collect->add_flag("--random", o->random, "Uniformly random actions (the paper's target exploration)");
  collect->add_flag("--train", o->train, "Learn with Sarsa(lambda) at the task's defaults while recording (the paper's source data)");
  collect->add_option("--agent", o->agent, "Replay this saved agent, learning off");
  collect->add_option("--save-agent", o->save_agent, "With --train: also save the trained agent here");
  collect->add_option("--max-steps", o->max_steps, "Episode cap")->capture_default_str();
  collect->add_option("--out", o->out, "Dataset file to write (.pt)")->required();
  table.add(collect, [o, &global] { run_collect(*o, global); });

  auto im = std::make_shared<ImportOptions>();
  auto* import = data->add_subcommand("import", "Make a dataset file from your own task's transitions (NumPy arrays in an .npz)");
  import->add_option("--task", im->task, "Task JSON: {\"name\", \"state_variables\": [{\"name\", \"low\", \"high\"}], \"actions\": [names]}")
      ->required();
  import
      ->add_option("--arrays", im->arrays,
                   ".npz (numpy.savez) of states [N, m], actions [N] int64, next_states [N, m]; optional rewards [N], terminated [N] bool")
      ->required();
  import->add_option("--out", im->out, "Dataset file to write (.pt)")->required();
  table.add(import, [im] { run_import(*im); });

  auto path = std::make_shared<std::string>();
  auto* info = data->add_subcommand("info", "Print a dataset's metadata and counts as JSON");
  info->add_option("file", *path, "Dataset file")->required();
  table.add(info, [path] {
    const TransitionDataset dataset = load_dataset(*path);
    nlohmann::json summary = dataset_summary(dataset);
    summary["task"] = task_to_json(dataset.task);
    std::cout << summary.dump(2) << std::endl;
  });
}

}  // namespace game::cli
