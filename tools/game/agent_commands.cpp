// `game agent train` and `game agent eval`: tile-coded Sarsa(lambda) on a task.

#include <iostream>
#include <memory>
#include <optional>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "envs/registry.h"
#include "game/cli.h"
#include "game/progress.h"
#include "rl/agent_file.h"
#include "rl/episode_runner.h"
#include "rl/learning_curve.h"
#include "rl/learning_defaults.h"
#include "util/atomic_file.h"
#include "util/errors.h"

namespace game::cli {

namespace {

// Options left unset take the task's learning defaults.
struct TrainOptions {
  std::string env;
  int episodes = 100;
  std::optional<double> alpha, lambda, gamma, epsilon, trace_cutoff, threshold;
  std::optional<int> tilings;
  std::string tiles;
  int max_steps = 5000;
  std::string out;
  std::string curve;
};

nlohmann::json settings_json(const SarsaLambda& agent) {
  const auto& s = agent.settings();
  const auto& c = agent.coder().spec();
  return {{"sarsa", {{"alpha", s.alpha}, {"lambda", s.lambda}, {"gamma", s.gamma}, {"epsilon", s.epsilon}, {"trace_cutoff", s.trace_cutoff}}},
          {"tile_coding", {{"layout", layout_name(c.layout)}, {"tilings", c.tilings}, {"tiles", c.tiles}, {"table_size", c.table_size}}}};
}

void write_curve(const std::string& path, const std::vector<EpisodeResult>& episodes) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << "episode,steps,return\n";
    for (std::size_t i = 0; i < episodes.size(); ++i)
      out << i + 1 << ',' << episodes[i].steps << ',' << fmt::format("{:.17g}", episodes[i].total_reward) << '\n';
  });
}

void run_train(const TrainOptions& o, const GlobalOptions& global) {
  if (o.episodes < 1) throw InputError(fmt::format("--episodes must be >= 1, got {}", o.episodes));
  if (o.max_steps < 1) throw InputError(fmt::format("--max-steps must be >= 1, got {}", o.max_steps));
  auto env = make_environment(o.env, {o.max_steps});
  const TaskSpec& task = env->spec();
  LearningDefaults d = learning_defaults(task);
  if (o.alpha) d.sarsa.alpha = *o.alpha;
  if (o.lambda) d.sarsa.lambda = *o.lambda;
  if (o.gamma) d.sarsa.gamma = *o.gamma;
  if (o.epsilon) d.sarsa.epsilon = *o.epsilon;
  if (o.trace_cutoff) d.sarsa.trace_cutoff = *o.trace_cutoff;
  if (o.threshold) d.threshold_steps = *o.threshold;
  if (o.tilings) d.tile_coding.tilings = *o.tilings;
  if (!o.tiles.empty()) {
    auto tiles = parse_int_list(o.tiles, "--tiles");
    if (tiles.size() == 1) tiles.assign(static_cast<std::size_t>(task.num_state_variables()), tiles[0]);
    if (tiles.size() != static_cast<std::size_t>(task.num_state_variables()))
      throw InputError(fmt::format("--tiles: give 1 or {} values for {}, got {}", task.num_state_variables(), task.name, tiles.size()));
    d.tile_coding.tiles = tiles;
  }
  SarsaLambda agent(std::shared_ptr<const TileCoder>(make_tile_coder(d.tile_coding)), task.num_actions(), d.sarsa,
                    derive_seed(global.seed, kAgentStream));

  Progress progress("agent train " + task.name);
  std::vector<EpisodeResult> so_far;
  long total_steps = 0;
  const auto episodes = train_agent(*env, agent, o.episodes, global.seed, [&](int i, const EpisodeResult& r) {
    so_far.push_back(r);
    total_steps += r.steps;
    progress.update([&] {
      return fmt::format("episode {}/{}  steps {}  mean(10) {:.1f}  {:.1f}s", i + 1, o.episodes, r.steps,
                         mean_steps(so_far, so_far.size(), 10), progress.elapsed_seconds());
    });
  });
  const double seconds = progress.elapsed_seconds();
  progress.finish(fmt::format("{} episodes, {} steps, mean(10) {:.1f}, {:.3f}s", o.episodes, total_steps,
                              mean_steps(episodes, episodes.size(), 10), seconds));

  if (!o.out.empty()) save_agent(o.out, agent, {task, global.seed, o.episodes});
  if (!o.curve.empty()) write_curve(o.curve, episodes);

  const auto reached = episodes_to_threshold(episodes, d.threshold_steps);
  long goals = 0;
  for (const auto& r : episodes) goals += r.terminated ? 1 : 0;
  nlohmann::json summary = {{"env", task.name},
                            {"episodes", o.episodes},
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
  summary.update(settings_json(agent));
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
  auto env = make_environment(loaded.info.task.name, {o.max_steps});
  if (env->spec() != loaded.info.task)
    throw InputError(fmt::format("{}: the agent's task metadata does not match environment '{}'", o.agent, loaded.info.task.name));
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
  train->add_option("--env", t->env, "Environment name (mc2d, mc3d)")->required();
  train->add_option("--episodes", t->episodes, "Episodes to train")->capture_default_str();
  train->add_option("--alpha", t->alpha, "Step size for the whole (divided by the active tiles; default: per task)");
  train->add_option("--lambda", t->lambda, "Trace decay (default: per task)");
  train->add_option("--gamma", t->gamma, "Discount (default: 1)");
  train->add_option("--epsilon", t->epsilon, "Exploration rate (default: per task)");
  train->add_option("--trace-cutoff", t->trace_cutoff, "Drop traces below this (default: 0.01)");
  train->add_option("--tilings", t->tilings, "Number of tilings (default: 8)");
  train->add_option("--tiles", t->tiles, "Tiles per variable: one value for all, or one per variable (default: 8)");
  train->add_option("--threshold", t->threshold, "Moving average of steps (window 10) reported as learned (default: mc2d 200, mc3d 1000)");
  train->add_option("--max-steps", t->max_steps, "Episode cap")->capture_default_str();
  train->add_option("--out", t->out, "Write the trained agent here");
  train->add_option("--curve", t->curve, "Write the learning curve CSV (episode,steps,return) here");
  table.add(train, [t, &global] { run_train(*t, global); });

  auto e = std::make_shared<EvalOptions>();
  auto* eval = agent->add_subcommand("eval", "Run a saved agent without learning; prints JSON of steps per episode");
  eval->add_option("--agent", e->agent, "Agent file from `game agent train --out`")->required();
  eval->add_option("--episodes", e->episodes, "Episodes to run")->capture_default_str();
  eval->add_option("--epsilon", e->epsilon, "Exploration rate while evaluating")->capture_default_str();
  eval->add_option("--max-steps", e->max_steps, "Episode cap")->capture_default_str();
  table.add(eval, [e, &global] { run_eval(*e, global); });
}

}  // namespace game::cli
