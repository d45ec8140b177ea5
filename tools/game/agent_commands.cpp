// `game agent train` and `game agent eval`: tile-coded Sarsa(lambda) on a task.

#include <iostream>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "envs/registry.h"
#include "game/cli.h"
#include "game/file_options.h"
#include "game/decider_commands.h"
#include "game/agent_transfer_command.h"
#include "game/progress.h"
#include "game/train_options.h"
#include "rl/agent_file.h"
#include "rl/episode_runner.h"
#include "rl/learning_curve.h"
#include "rl/learning_defaults.h"
#include "transfer/transfer_method.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/memory_budget.h"

namespace game::cli {

namespace {

void write_curve(const std::string& path, const std::vector<EpisodeResult>& episodes) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << "episode,steps,return\n";
    for (std::size_t i = 0; i < episodes.size(); ++i)
      out << i + 1 << ',' << episodes[i].steps << ',' << fmt::format("{:.17g}", episodes[i].total_reward) << '\n';
  });
}

void run_train(const TrainOptions& o, const GlobalOptions& global) {
  check_file_options({{"--init", o.init}}, {{"--out", o.out}, {"--curve", o.curve}});
  if (is_smdp_task(o.env)) return run_decider_train(o, global);
  if (o.hours) throw InputError(fmt::format("--hours counts simulated time, for SMDP tasks; {} trains for --episodes", o.env));
  if (o.shared_weights) throw InputError("--shared-weights is for SMDP tasks' several deciders");
  if (!o.init.empty()) throw InputError(fmt::format("--init is for SMDP tasks; {}'s transfer runs in `game experiment`", o.env));
  const int episodes_to_train = o.episodes.value_or(100);
  const int max_steps = o.max_steps.value_or(5000);
  if (episodes_to_train < 1) throw InputError(fmt::format("--episodes must be >= 1, got {}", episodes_to_train));
  if (max_steps < 1) throw InputError(fmt::format("--max-steps must be >= 1, got {}", max_steps));
  refuse_beyond_memory(2.0L * episodes_to_train * sizeof(EpisodeResult), "agent train",
                       fmt::format("the learning curve of {} episodes, twice", episodes_to_train), "lower --episodes");
  auto env = make_environment(o.env, {max_steps});
  const TaskSpec& task = env->spec();
  const LearningDefaults d = learning_settings(o, task);
  SarsaLambda agent(std::shared_ptr<const TileCoder>(make_tile_coder(d.tile_coding)), task.num_actions(), d.sarsa,
                    derive_seed(global.seed, kAgentStream));

  Progress progress("agent train " + task.name);
  std::vector<EpisodeResult> so_far;
  long total_steps = 0;
  const auto episodes = train_agent(*env, agent, episodes_to_train, global.seed, [&](int i, const EpisodeResult& r) {
    so_far.push_back(r);
    total_steps += r.steps;
    progress.update([&] {
      return fmt::format("episode {}/{}  steps {}  mean(10) {:.1f}  {:.1f}s", i + 1, episodes_to_train, r.steps,
                         mean_steps(so_far, so_far.size(), 10), progress.elapsed_seconds());
    });
  });
  const double seconds = progress.elapsed_seconds();
  progress.finish(fmt::format("{} episodes, {} steps, mean(10) {:.1f}, {:.3f}s", episodes_to_train, total_steps,
                              mean_steps(episodes, episodes.size(), 10), seconds));

  if (!o.out.empty()) save_agent(o.out, agent, {task, global.seed, episodes_to_train});
  if (!o.curve.empty()) write_curve(o.curve, episodes);

  const auto reached = episodes_to_threshold(episodes, d.threshold_steps);
  long goals = 0;
  for (const auto& r : episodes) goals += r.terminated ? 1 : 0;
  nlohmann::json summary = {{"env", task.name},
                            {"episodes", episodes_to_train},
                            {"seed", global.seed},
                            {"total_steps", total_steps},
                            {"goals_reached", goals},
                            {"mean_steps_first_10", mean_steps(episodes, 10, 10)},
                            {"mean_steps_last_10", mean_steps(episodes, episodes.size(), 10)},
                            {"threshold_steps", d.threshold_steps},
                            {"episodes_to_threshold", reached ? nlohmann::json(*reached) : nlohmann::json(nullptr)},
                            {"seconds", seconds},
                            {"steps_per_second", seconds > 0 ? total_steps / seconds : 0.0},
                            {"agent", o.out.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.out)},
                            {"curve", o.curve.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.curve)}};
  summary.update(settings_json(agent.settings(), agent.coder().spec()));
  std::cout << summary.dump(2) << std::endl;
}

struct EvalOptions {
  std::string agent;
  int episodes = 10;
  int max_steps = 5000;
  double epsilon = 0.0;
};

void run_eval(const EvalOptions& o, const GlobalOptions& global) {
  if (o.episodes < 1) throw InputError(fmt::format("--episodes must be >= 1, got {}", o.episodes));
  LoadedAgent loaded = load_agent(o.agent, derive_seed(global.seed, kAgentStream));
  if (is_smdp_task(loaded.info.task.name)) return run_decider_eval(o.agent, std::move(loaded), o.episodes, o.epsilon, global);
  auto env = make_environment(loaded.info.task.name, {o.max_steps});
  if (env->spec() != loaded.info.task)
    throw InputError(fmt::format("{}: the agent's task metadata does not match environment '{}' ({})", o.agent, loaded.info.task.name,
                                 loaded.info.task.difference(env->spec())));
  loaded.agent->set_learning(false);
  loaded.agent->set_epsilon(o.epsilon);
  std::vector<EpisodeResult> episodes;
  for (int i = 0; i < o.episodes; ++i)
    episodes.push_back(run_episode(*env, *loaded.agent, derive_seed(global.seed, kEpisodeStream, static_cast<std::uint64_t>(i))));
  nlohmann::json steps = nlohmann::json::array();
  long goals = 0;
  for (const auto& r : episodes) {
    steps.push_back(r.steps);
    goals += r.terminated ? 1 : 0;
  }
  std::cout << nlohmann::json{{"env", loaded.info.task.name},
                              {"agent", o.agent},
                              {"episodes", o.episodes},
                              {"epsilon", o.epsilon},
                              {"mean_steps", mean_steps(episodes, episodes.size(), episodes.size())},
                              {"goals_reached", goals},
                              {"steps", steps}}
                   .dump(2)
            << std::endl;
}

}  // namespace

void register_agent_commands(CLI::App& app, const GlobalOptions& global, CommandTable& table) {
  auto* agent = app.add_subcommand("agent", "Train and evaluate tile-coded Sarsa(lambda) agents");
  agent->require_subcommand(1);

  auto t = std::make_shared<TrainOptions>();
  auto* train = agent->add_subcommand("train", "Train Sarsa(lambda) with CMAC tile coding; prints a JSON summary on stdout");
  train->add_option("--env", t->env, "Environment name (" + fmt::format("{}", fmt::join(environment_names(), ", ")) + ")")->required();
  train->add_option("--episodes", t->episodes, "Episodes to train (MDP tasks, default 100; SMDP tasks: a cap besides --hours)");
  train->add_option("--hours", t->hours, "SMDP tasks: simulated hours to train (default 4, the paper's source training)");
  train->add_option("--init", t->init, "SMDP tasks: start from this agent file (e.g. from `agent transfer`) instead of zero weights");
  train->add_flag("--shared-weights", t->shared_weights,
                  "SMDP tasks: all deciders read and update one set of weights (default: each its own, as the paper; see rl/sarsa_deciders.h)");
  train->add_option("--alpha", t->alpha, "Step size for the whole (divided by the active tiles; default: per task)");
  train->add_option("--lambda", t->lambda, "Trace decay (default: per task)");
  train->add_option("--gamma", t->gamma, "Discount (default: 1)");
  train->add_option("--epsilon", t->epsilon, "Exploration rate (default: per task)");
  train->add_option("--trace-cutoff", t->trace_cutoff, "Drop traces below this (default: 0.01)");
  train->add_option("--tilings", t->tilings, "Number of tilings (default: the task family's, `game env info`)");
  train->add_option("--tiles", t->tiles, "Tiles per variable: one value for all, or one per variable (default: the task family's)");
  train->add_option("--threshold", t->threshold, "MDP tasks: moving average of steps (window 10) reported as learned (default: the task's)");
  train->add_option("--max-steps", t->max_steps, "MDP tasks: episode cap (default 5000)");
  train->add_option("--out", t->out, "Write the trained agent here");
  train->add_option("--curve", t->curve, "Write the learning curve CSV here (episode,steps,return; SMDP tasks: episode,sim_hours,seconds)");
  table.add(train, [t, &global] { run_train(*t, global); });

  auto x = std::make_shared<AgentTransferOptions>();
  auto* transfer = agent->add_subcommand("transfer", "Start a target task's agent file from a source agent file by a transfer method (weights, not priors)");
  transfer->add_option("--source", x->source, "Source agent file (from `agent train --out`)")->required();
  transfer->add_option("--target-env", x->target_env, "Target task, of the source's family")->required();
  transfer->add_option("--mapping", x->mapping, "'handcoded' (the family's), or 'state genes|action genes' by index or source name");
  transfer->add_option("--out", x->out, "Write the target agent file here")->required();
  transfer->add_option("--method", x->method,
                       "Transfer method: " + fmt::format("{}", fmt::join(transfer_method_names(), ", ")) + " (default: the target family's)");
  transfer->add_option("--transfer-settings", x->settings, "The method's settings as a JSON object (transfer/transfer_method.h)");
  transfer->add_option("--weight-scale", x->weight_scale, "The CMAC methods' factor on the transferred weights (default 1)");
  transfer->add_option("--rule", x->rule, "The CMAC methods' rule: 'jmlr2007' (Taylor, Stone & Liu's rho_CMAC, the default) or 'copy'");
  table.add(transfer, [x, &global] { run_agent_transfer(*x, global); });

  auto e = std::make_shared<EvalOptions>();
  auto* eval = agent->add_subcommand("eval", "Run a saved agent without learning; prints JSON of steps per episode (SMDP tasks: their seconds too)");
  eval->add_option("--agent", e->agent, "Agent file from `game agent train --out`")->required();
  eval->add_option("--episodes", e->episodes, "Episodes to run")->capture_default_str();
  eval->add_option("--epsilon", e->epsilon, "Exploration rate while evaluating")->capture_default_str();
  eval->add_option("--max-steps", e->max_steps, "Episode cap")->capture_default_str();
  table.add(eval, [e, &global] { run_eval(*e, global); });
}

}  // namespace game::cli
