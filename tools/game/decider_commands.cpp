#include "game/decider_commands.h"

#include <algorithm>
#include <cmath>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "envs/registry.h"
#include "game/file_options.h"
#include "game/progress.h"
#include "rl/agent_file.h"
#include "rl/episode_runner.h"
#include "rl/learning_defaults.h"
#include "rl/sarsa_deciders.h"
#include "stats/summary.h"
#include "transfer/decider_learning.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/memory_budget.h"

namespace game::cli {

nlohmann::json seconds_summary(const std::vector<double>& seconds) {
  const SampleSummary s = summarize(seconds);
  double squares = 0.0;
  for (double x : seconds) squares += (x - s.mean) * (x - s.mean);
  const double n = static_cast<double>(s.n);
  const double stderr_ = s.n > 1 ? std::sqrt(squares / (n - 1) / n) : 0.0;
  return {{"episodes", s.n}, {"mean_seconds", s.mean}, {"median_seconds", s.median}, {"stderr_seconds", stderr_}};
}


std::unique_ptr<SarsaDeciders> deciders_from(LoadedAgent&& loaded, const std::string& path, const DecisionProcess& process, std::uint64_t seed) {
  const TaskSpec& task = process.spec();
  if (loaded.info.task != task)
    throw InputError(
        fmt::format("{}: the agent was trained on {}, not {} ({})", path, loaded.info.task.name, task.name, loaded.info.task.difference(task)));
  try {
    return std::make_unique<SarsaDeciders>(process, loaded.release_weight_sets(), seed);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", path, e.what()));
  }
}

std::unique_ptr<SarsaDeciders> acting_deciders_from(LoadedAgent&& loaded, const std::string& path, const DecisionProcess& process,
                                                    std::uint64_t seed, double epsilon) {
  auto deciders = deciders_from(std::move(loaded), path, process, seed);
  deciders->set_learning(false);
  deciders->set_epsilon(epsilon);
  return deciders;
}

void run_decider_train(const TrainOptions& o, const GlobalOptions& global) {
  if (o.max_steps) throw InputError(fmt::format("--max-steps is for step-based tasks; {}'s episodes end by its own rules", o.env));
  if (o.threshold) throw InputError(fmt::format("--threshold (steps to the goal) is for step-based tasks, not {}", o.env));
  if (!o.init.empty() && o.shared_weights) throw InputError("--init keeps the weight sets of its file; it excludes --shared-weights");
  // The file's agents bring their own tiling and learning settings; a flag for them would be
  // ignored without a word.
  if (!o.init.empty())
    for (const auto& [given, flag] : {std::pair<bool, const char*>{o.alpha.has_value(), "--alpha"}, {o.lambda.has_value(), "--lambda"},
                                      {o.gamma.has_value(), "--gamma"}, {o.epsilon.has_value(), "--epsilon"},
                                      {o.trace_cutoff.has_value(), "--trace-cutoff"}, {o.tilings.has_value(), "--tilings"}, {!o.tiles.empty(), "--tiles"}})
      if (given) throw InputError(fmt::format("{}: with --init the agent file's own tiling and learning settings apply; leave it out", flag));
  const double hours = o.hours.value_or(4.0);
  check_simulated_hours(hours, "--hours");
  if (o.episodes && *o.episodes < 1) throw InputError(fmt::format("--episodes must be >= 1, got {}", *o.episodes));
  const std::unique_ptr<DecisionProcess> process = make_decision_process(o.env);
  const TaskSpec& task = process->spec();
  const LearningDefaults d = learning_settings(o, task);
  const std::uint64_t agent_seed = derive_seed(global.seed, kAgentStream);
  auto deciders_ptr = o.init.empty() ? std::make_unique<SarsaDeciders>(*process, d.tile_coding, d.sarsa, o.shared_weights, agent_seed)
                                    : deciders_from(load_agent(o.init, agent_seed), o.init, *process, agent_seed);
  SarsaDeciders& deciders = *deciders_ptr;

  Progress progress("agent train " + task.name);
  DeciderLearningSpec spec;
  spec.hours = hours;
  if (o.episodes) spec.max_episodes = *o.episodes;
  const DeciderLearningResult learned = learn_deciders(*process, deciders, spec, global.seed, [&](const DeciderLearningResult& r) {
    progress.update([&] {
      const std::size_t n = r.seconds.size();
      return fmt::format("{:.2f}/{} sim hours  episode {}  mean(100) {:.2f}s  {:.1f}s", r.simulated_hours(), hours, n,
                         r.mean_seconds(n > 100 ? n - 100 : 0, n), progress.elapsed_seconds());
    });
  });
  const double wall = progress.elapsed_seconds();
  const std::size_t n = learned.seconds.size();
  const double first_100 = learned.mean_seconds(0, std::min<std::size_t>(n, 100)), last_100 = learned.mean_seconds(n > 100 ? n - 100 : 0, n);
  progress.finish(fmt::format("{} episodes, {:.2f} sim hours, mean(100) {:.2f}s, {:.1f}s", n, learned.simulated_hours(), last_100, wall));
  std::string curve = "episode,sim_hours,seconds\n";
  for (std::size_t i = 0; i < n; ++i) curve += fmt::format("{},{:.6f},{:.1f}\n", i + 1, learned.sim_hours[i], learned.seconds[i]);

  if (!o.out.empty()) save_agents(o.out, deciders.weight_sets(), {task, global.seed, static_cast<long>(n)});
  if (!o.curve.empty()) write_file_atomically(o.curve, [&](std::ostream& out) { out << curve; });

  nlohmann::json summary = {{"env", task.name},
                            {"seed", global.seed},
                            {"sim_hours", learned.simulated_hours()},
                            {"episodes", n},
                            {"decisions", deciders.decisions()},
                            {"weights", deciders.shared() ? "shared" : "independent"},
                            {"mean_seconds_first_100", first_100},
                            {"mean_seconds_last_100", last_100},
                            {"wall_seconds", wall},
                            {"sim_seconds_per_wall_second", wall > 0 ? learned.simulated_hours() * kSecondsPerHour / wall : 0.0},
                            {"agent", o.out.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.out)},
                            {"curve", o.curve.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.curve)}};
  summary.update(settings_json(deciders.agent(0).settings(), deciders.agent(0).coder().spec()));
  std::cout << summary.dump(2) << std::endl;
}

void run_decider_eval(const std::string& path, LoadedAgent&& loaded, int episodes, double epsilon, const GlobalOptions& global) {
  const std::unique_ptr<DecisionProcess> process = make_decision_process(loaded.info.task.name);
  const std::unique_ptr<SarsaDeciders> deciders =
      acting_deciders_from(std::move(loaded), path, *process, derive_seed(global.seed, kAgentStream), epsilon);
  std::vector<double> seconds;
  nlohmann::json steps = nlohmann::json::array();
  long decisions = 0, truncated = 0;
  for (int e = 0; e < episodes; ++e) {
    const DecisionEpisode r = run_decision_episode(*process, *deciders, derive_seed(global.seed, kEpisodeStream, static_cast<std::uint64_t>(e)));
    seconds.push_back(r.seconds);
    steps.push_back(r.time);
    decisions += r.decisions;
    truncated += r.truncated ? 1 : 0;
  }
  nlohmann::json result = {{"env", process->spec().name}, {"agent", path}, {"epsilon", epsilon}, {"seed", global.seed}};
  result.update(seconds_summary(seconds));
  result["mean_decisions"] = static_cast<double>(decisions) / episodes;
  result["truncated"] = truncated;
  result[std::string(process->time_unit()) + "s"] = steps;
  std::cout << result.dump(2) << std::endl;
}

namespace {

// The policy of a rollout and its name: the agent file's deciders (learning off), or a fixed
// policy of the task's family.
std::pair<std::unique_ptr<DecisionPolicy>, std::string> rollout_policy(const DeciderRolloutOptions& o, DecisionProcess& process,
                                                                       const GlobalOptions& global) {
  const std::uint64_t seed = derive_seed(global.seed, kAgentStream);
  if (o.agent.empty()) {
    const TaskFamily& family = task_family(o.env);
    const std::string name = o.policy.empty() ? family.fixed_policies().front() : o.policy;
    return {family.fixed_policy(name, process, seed), name};
  }
  if (!o.policy.empty() && o.policy != "learned") throw InputError(fmt::format("--agent gives the policy; it excludes --policy {}", o.policy));
  return {acting_deciders_from(load_agent(o.agent, seed), o.agent, process, seed, o.epsilon), "learned"};
}

}  // namespace

void run_decider_rollout(const DeciderRolloutOptions& o, const GlobalOptions& global) {
  if (o.episodes < 1) throw InputError(fmt::format("--episodes must be >= 1, got {}", o.episodes));
  check_file_options({{"--agent", o.agent}}, {{"--trace", o.trace}});
  const std::unique_ptr<DecisionProcess> process = make_decision_process(o.env);
  auto [policy, policy_name] = rollout_policy(o, *process, global);
  std::vector<double> seconds;
  long decisions = 0;
  nlohmann::json recorded = nlohmann::json::object();
  Progress progress("env rollout " + process->spec().name);
  auto run_all = [&](std::ostream* trace) {
    const std::unique_ptr<RolloutRecorder> recorder = task_family(o.env).rollout_recorder(*process, trace);
    DecisionPolicy& acting = recorder->policy(*policy);
    for (int e = 0; e < o.episodes; ++e) {
      recorder->begin_episode(e);
      const DecisionEpisode r = run_decision_episode(*process, acting, derive_seed(global.seed, kEpisodeStream, static_cast<std::uint64_t>(e)));
      recorder->end_episode();
      seconds.push_back(r.seconds);
      decisions += r.decisions;
      progress.update([&] { return fmt::format("episode {}/{}", e + 1, o.episodes); });
    }
    recorder->add_summary(recorded);
  };
  if (o.trace.empty())
    run_all(nullptr);
  else
    write_file_atomically(o.trace, [&](std::ostream& out) { run_all(&out); });
  const double wall = progress.elapsed_seconds();
  progress.finish(fmt::format("{} episodes, {:.1f}s", o.episodes, wall));

  double simulated = 0.0;
  for (double s : seconds) simulated += s;
  nlohmann::json result = {{"env", process->spec().name}, {"policy", policy_name}, {"seed", global.seed}};
  result.update(seconds_summary(seconds));
  result.update(recorded);
  result["mean_decisions"] = static_cast<double>(decisions) / o.episodes;
  result["wall_seconds"] = wall;
  result["sim_seconds_per_wall_second"] = wall > 0 ? simulated / wall : 0.0;
  if (!o.agent.empty()) result["agent"] = o.agent;
  if (!o.trace.empty()) result["trace"] = o.trace;
  std::cout << result.dump(2) << std::endl;
}

}  // namespace game::cli
