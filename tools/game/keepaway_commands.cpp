#include "game/keepaway_commands.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "envs/keepaway/keepaway_decision_process.h"
#include "envs/keepaway/keeper_policy.h"
#include "envs/keepaway/trace_writer.h"
#include "envs/registry.h"
#include "game/file_options.h"
#include "game/progress.h"
#include "mapping/intertask_mapping.h"
#include "rl/agent_file.h"
#include "rl/episode_runner.h"
#include "rl/learning_defaults.h"
#include "rl/sarsa_deciders.h"
#include "stats/summary.h"
#include "transfer/decider_learning.h"
#include "transfer/transfer_method.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/memory_budget.h"

namespace game::cli {

using namespace keepaway;

namespace {

constexpr double kSecondsPerHour = 3600.0;

nlohmann::json seconds_summary(const std::vector<double>& seconds) {
  const SampleSummary s = summarize(seconds);
  double squares = 0.0;
  for (double x : seconds) squares += (x - s.mean) * (x - s.mean);
  const double n = static_cast<double>(s.n);
  const double stderr_ = s.n > 1 ? std::sqrt(squares / (n - 1) / n) : 0.0;
  return {{"episodes", s.n}, {"mean_seconds", s.mean}, {"median_seconds", s.median}, {"stderr_seconds", stderr_}};
}

}  // namespace

std::unique_ptr<SarsaDeciders> keepers_from(LoadedAgent&& loaded, const std::string& path, const DecisionProcess& process, std::uint64_t seed) {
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

void run_keepaway_transfer(const KeepawayTransferOptions& o, const GlobalOptions& global) {
  check_file_options({{"--source", o.source}}, {{"--out", o.out}});
  const std::unique_ptr<TransferMethod> cmac = make_transfer_method("cmac weights", {{"cmac_transfer", o.rule}, {"weight_scale", o.weight_scale}});
  const auto loaded_ptr = std::make_shared<const LoadedAgent>(load_agent(o.source, derive_seed(global.seed, kAgentStream)));
  const LoadedAgent& loaded = *loaded_ptr;
  if (!is_keepaway_name(loaded.info.task.name))
    throw InputError(fmt::format("{}: a {} agent; CMAC weight transfer is for Keepaway (Mountain Car transfers by Q-value reuse)", o.source,
                                 loaded.info.task.name));
  parse_keepaway_name(o.target_env);  // refuses a task that is not Keepaway's
  const std::unique_ptr<DecisionProcess> process = make_decision_process(o.target_env);
  const TaskSpec& target = process->spec();
  const IntertaskMapping mapping = o.mapping == "handcoded" ? hand_coded_mapping(loaded.info.task, target)
                                                            : parse_mapping(o.mapping, loaded.info.task, target);
  const LearningDefaults d = learning_defaults(target);
  const bool shared = loaded.others.empty();
  SarsaDeciders keepers(*process, d.tile_coding, loaded.agent->settings(), shared, derive_seed(global.seed, kAgentStream));
  cmac->prepare(loaded_ptr, target, &mapping)->apply(keepers.mutable_weight_sets(), global.seed);
  save_agents(o.out, keepers.weight_sets(), {target, global.seed, 0});
  std::cout << nlohmann::json{{"source", o.source},
                              {"source_env", loaded.info.task.name},
                              {"target_env", target.name},
                              {"mapping", mapping_names_json(mapping, loaded.info.task, target)},
                              {"mapping_id", mapping.id()},
                              {"weight_sets", keepers.weight_sets().size()},
                              {"weight_scale", o.weight_scale},
                              {"cmac_transfer", o.rule},
                              {"out", o.out}}
                   .dump(2)
            << std::endl;
}

void run_keepaway_train(const TrainOptions& o, const GlobalOptions& global) {
  if (o.max_steps) throw InputError("--max-steps is for Mountain Car; Keepaway episodes end by the referee");
  if (o.threshold) throw InputError("--threshold (steps to the goal) is for Mountain Car");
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
  auto keepers_ptr = o.init.empty() ? std::make_unique<SarsaDeciders>(*process, d.tile_coding, d.sarsa, o.shared_weights, derive_seed(global.seed, kAgentStream))
                                    : keepers_from(load_agent(o.init, derive_seed(global.seed, kAgentStream)), o.init, *process,
                                                   derive_seed(global.seed, kAgentStream));
  SarsaDeciders& keepers = *keepers_ptr;

  Progress progress("agent train " + task.name);
  DeciderLearningSpec spec;
  spec.hours = hours;
  if (o.episodes) spec.max_episodes = *o.episodes;
  const DeciderLearningResult learned = learn_deciders(*process, keepers, spec, global.seed, [&](const DeciderLearningResult& r) {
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

  if (!o.out.empty()) save_agents(o.out, keepers.weight_sets(), {task, global.seed, static_cast<long>(n)});
  if (!o.curve.empty()) write_file_atomically(o.curve, [&](std::ostream& out) { out << curve; });

  nlohmann::json summary = {{"env", task.name},
                            {"seed", global.seed},
                            {"sim_hours", learned.simulated_hours()},
                            {"episodes", n},
                            {"decisions", keepers.decisions()},
                            {"weights", keepers.shared() ? "shared" : "independent"},
                            {"mean_seconds_first_100", first_100},
                            {"mean_seconds_last_100", last_100},
                            {"wall_seconds", wall},
                            {"sim_seconds_per_wall_second", wall > 0 ? learned.simulated_hours() * kSecondsPerHour / wall : 0.0},
                            {"agent", o.out.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.out)},
                            {"curve", o.curve.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.curve)}};
  summary.update(settings_json(keepers.agent(0).settings(), keepers.agent(0).coder().spec()));
  std::cout << summary.dump(2) << std::endl;
}

void run_keepaway_rollout(const KeepawayRolloutOptions& o, const GlobalOptions& global, LoadedAgent* loaded) {
  if (o.episodes < 1) throw InputError(fmt::format("--episodes must be >= 1, got {}", o.episodes));
  check_file_options({{"--agent", o.agent}}, {{"--trace", o.trace}});
  // The decision process's own Keepaway SMDP: the rollout reads its ends and traces its cycles.
  KeepawayDecisionProcess process(parse_keepaway_name(o.env));
  KeepawaySmdp& task = process.smdp();
  std::unique_ptr<KeeperPolicy> policy;
  std::string policy_name = o.policy;
  if (!o.agent.empty()) {
    if (!policy_name.empty() && policy_name != "learned")
      throw InputError(fmt::format("--agent gives the policy; it excludes --policy {}", policy_name));
    policy_name = "learned";
    auto learned = keepers_from(loaded ? std::move(*loaded) : load_agent(o.agent, derive_seed(global.seed, kAgentStream)), o.agent, process,
                                derive_seed(global.seed, kAgentStream));
    learned->set_learning(false);
    learned->set_epsilon(o.epsilon);
    policy = std::move(learned);
  } else {
    if (policy_name.empty()) policy_name = "handcoded";
    policy = make_fixed_policy(policy_name, task, derive_seed(global.seed, kAgentStream));
  }

  std::vector<double> seconds;
  std::map<std::string, int> ends;
  long decisions = 0;
  Progress progress("env rollout " + task.spec().name);
  auto run_all = [&](KeeperPolicy& p, TraceWriter* trace) {
    for (int e = 0; e < o.episodes; ++e) {
      if (trace) trace->begin_episode(e);
      const auto r = run_keepaway_episode(task, p, derive_seed(global.seed, kEpisodeStream, static_cast<std::uint64_t>(e)));
      if (trace) trace->end_episode(task);
      seconds.push_back(r.seconds);
      ++ends[episode_end_name(r.end)];
      decisions += r.decisions;
      progress.update([&] { return fmt::format("episode {}/{}", e + 1, o.episodes); });
    }
  };
  if (o.trace.empty()) {
    run_all(*policy, nullptr);
  } else {
    write_file_atomically(o.trace, [&](std::ostream& out) {
      TraceWriter trace(out, task);
      task.set_cycle_observer([&](const KeepawaySmdp& t) { trace.cycle(t); });
      TracedPolicy traced(*policy, trace, task);
      run_all(traced, &trace);
      task.set_cycle_observer({});
    });
  }
  const double wall = progress.elapsed_seconds();
  progress.finish(fmt::format("{} episodes, {:.1f}s", o.episodes, wall));

  double simulated = 0.0;
  for (double s : seconds) simulated += s;
  nlohmann::json result = {{"env", task.spec().name}, {"policy", policy_name}, {"seed", global.seed}};
  result.update(seconds_summary(seconds));
  result["ends"] = ends;
  result["mean_decisions"] = static_cast<double>(decisions) / o.episodes;
  result["wall_seconds"] = wall;
  result["sim_seconds_per_wall_second"] = wall > 0 ? simulated / wall : 0.0;
  if (!o.agent.empty()) result["agent"] = o.agent;
  if (!o.trace.empty()) result["trace"] = o.trace;
  std::cout << result.dump(2) << std::endl;
}

}  // namespace game::cli
