#include "data/collect.h"

#include <algorithm>

#include <fmt/format.h>

#include "envs/mdp_decision_process.h"
#include "rl/episode_runner.h"
#include "util/errors.h"

namespace game {

TransitionKind parse_transition_kind(const std::string& name) {
  if (name == "decision") return TransitionKind::Decision;
  if (name == "cycle") return TransitionKind::Cycle;
  throw InputError(fmt::format("--transition must be 'decision' or 'cycle', got '{}'", name));
}

const char* transition_kind_name(TransitionKind kind) { return kind == TransitionKind::Cycle ? "cycle" : "decision"; }

namespace {

// Each decider's decision waiting for its outcome (the decider's next decision, or the end).
struct Pending {
  bool open = false;
  std::vector<double> state;
  int action = 0;
  long time = 0;
};

void record_decisions(DecisionProcess& process, DecisionPolicy& policy, TransitionDataset& data, std::vector<Pending>& pending) {
  const double rate = process.reward_per_step();
  std::vector<double> next;
  auto close = [&](Pending& p, const std::vector<double>& next_state, bool terminal) {
    const long duration = process.time() - p.time;
    data.add(p.state, p.action, rate * static_cast<double>(duration), next_state, terminal, duration);
    p.open = false;
  };
  while (!process.done()) {
    const int d = process.decider();
    Pending& p = pending[static_cast<std::size_t>(d)];
    if (p.open) close(p, process.state(), false);
    const int action = policy.choose(d, process.state(), process.time());
    p = {true, process.state(), action, process.time()};
    process.act(action);
  }
  for (std::size_t d = 0; d < pending.size(); ++d) {
    if (!pending[d].open) continue;
    process.observe(static_cast<int>(d), next);
    close(pending[d], next, !process.truncated());
  }
}

}  // namespace

TransitionDataset dataset_of(const TaskSpec& task, const CollectionPlan& plan) {
  TransitionDataset data;
  data.task = task;
  data.seed = plan.seed;
  data.collection = plan.collection;
  data.transition = transition_kind_name(plan.transition);
  return data;
}

TransitionDataset collect(DecisionProcess& process, DecisionPolicy& policy, const CollectionPlan& plan, const EpisodeProgress& progress) {
  if (plan.episodes <= 0 && plan.simulated_hours <= 0) throw InputError("a collection needs a number of episodes or of simulated hours");
  if (plan.simulated_hours > 0 && process.seconds_per_step() <= 0)
    throw InputError(fmt::format("{} counts no simulated time: give a number of episodes", process.spec().name));
  TransitionDataset data = dataset_of(process.spec(), plan);
  if (plan.transition == TransitionKind::Cycle) {
    const double rate = process.reward_per_step();
    process.set_base_step_observer([&](const BaseStepTransition& t) { data.add(*t.state, t.action, rate, *t.next_state, t.terminated, 1); });
  }
  const double budget_steps = plan.simulated_hours > 0 ? plan.simulated_hours * 3600.0 / process.seconds_per_step() : 0.0;
  double steps = 0;
  std::vector<Pending> pending(static_cast<std::size_t>(process.num_deciders()));
  for (long i = 0; plan.episodes <= 0 || i < plan.episodes; ++i) {
    if (budget_steps > 0 && steps >= budget_steps) break;
    const std::uint64_t seed = derive_seed(plan.seed, kEpisodeStream, static_cast<std::uint64_t>(plan.first_episode + i));
    if (plan.transition == TransitionKind::Decision) {
      policy.begin_episode();
      process.reset(seed);
      for (auto& p : pending) p.open = false;
      record_decisions(process, policy, data, pending);
      policy.end_episode(process.time(), process.truncated());
    } else {
      run_decision_episode(process, policy, seed);  // the base-step observer records the cycles
    }
    steps += static_cast<double>(process.time());
    data.episodes = i + 1;
    if (progress) progress(static_cast<int>(i), static_cast<long>(data.size()));
  }
  process.set_base_step_observer({});
  return data;
}

long exploration_parts(const CollectionPlan& plan, long per_part) {
  if (plan.episodes <= 0 || plan.simulated_hours > 0) throw ProgrammingError("an exploration in parts needs a number of episodes and no hours");
  if (per_part < 1) throw ProgrammingError(fmt::format("an exploration part needs at least one episode, got {}", per_part));
  return (plan.episodes + per_part - 1) / per_part;
}

TransitionDataset collect_part(DecisionProcess& process, const CollectionPlan& plan, long per_part, long part) {
  if (part < 0 || part >= exploration_parts(plan, per_part)) throw ProgrammingError(fmt::format("exploration part {} out of range", part));
  CollectionPlan mine = plan;
  mine.first_episode = plan.first_episode + part * per_part;
  mine.episodes = std::min(per_part, plan.episodes - part * per_part);
  RandomDecisions policy(process.spec().num_actions(), plan.seed, mine.first_episode);
  return collect(process, policy, mine);
}

TransitionDataset join_parts(const std::vector<TransitionDataset>& parts) {
  if (parts.empty()) throw ProgrammingError("join_parts: no parts");
  TransitionDataset all = parts.front();
  for (std::size_t k = 1; k < parts.size(); ++k) {
    const TransitionDataset& p = parts[k];
    all.states.insert(all.states.end(), p.states.begin(), p.states.end());
    all.actions.insert(all.actions.end(), p.actions.begin(), p.actions.end());
    all.rewards.insert(all.rewards.end(), p.rewards.begin(), p.rewards.end());
    all.next_states.insert(all.next_states.end(), p.next_states.begin(), p.next_states.end());
    all.terminated.insert(all.terminated.end(), p.terminated.begin(), p.terminated.end());
    all.durations.insert(all.durations.end(), p.durations.begin(), p.durations.end());
    all.episodes += p.episodes;
  }
  return all;
}

TransitionDataset collect_random(Environment& env, int episodes, std::uint64_t seed, const EpisodeProgress& progress) {
  MdpDecisionProcess process(env);
  RandomDecisions policy(env.num_actions(), seed);
  return collect(process, policy, {episodes, 0.0, seed, TransitionKind::Decision, "random"}, progress);
}

TransitionDataset collect_with_agent(Environment& env, SarsaLambda& agent, int episodes, std::uint64_t seed, const EpisodeProgress& progress) {
  TransitionDataset data;
  data.task = env.spec();
  data.seed = seed;
  data.collection = agent.learning() ? "train" : "agent";
  data.episodes = episodes;
  train_agent(
      env, agent, episodes, seed,
      [&](int i, const EpisodeResult&) {
        if (progress) progress(i, static_cast<long>(data.size()));
      },
      [&](const std::vector<double>& s, int a, double r, const std::vector<double>& s2, bool terminal) { data.add(s, a, r, s2, terminal); });
  return data;
}

}  // namespace game
