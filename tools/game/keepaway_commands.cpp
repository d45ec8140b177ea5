#include "game/keepaway_commands.h"

#include <algorithm>
#include <iostream>
#include <map>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "envs/keepaway/keepaway_decision_process.h"
#include "envs/keepaway/keeper_policy.h"
#include "envs/keepaway/trace_writer.h"
#include "envs/registry.h"
#include "game/decider_commands.h"
#include "game/file_options.h"
#include "game/progress.h"
#include "mapping/intertask_mapping.h"
#include "rl/agent_file.h"
#include "rl/episode_runner.h"
#include "rl/learning_defaults.h"
#include "rl/sarsa_deciders.h"
#include "transfer/transfer_method.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/memory_budget.h"

namespace game::cli {

using namespace keepaway;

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
    auto learned = deciders_from(loaded ? std::move(*loaded) : load_agent(o.agent, derive_seed(global.seed, kAgentStream)), o.agent, process,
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
      const auto r = run_keepaway_episode(process, p, derive_seed(global.seed, kEpisodeStream, static_cast<std::uint64_t>(e)));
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
