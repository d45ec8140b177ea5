#include "experiments/runner/keepaway_domain.h"

#include <algorithm>

#include <fmt/format.h>

#include "data/collect.h"
#include "data/dataset_file.h"
#include "envs/keepaway/keepaway_config.h"
#include "envs/keepaway/keepaway_smdp.h"
#include "envs/registry.h"
#include "experiments/runner/record_fields.h"
#include "experiments/runner/search_summary.h"
#include "rl/episode_runner.h"
#include "rl/learning_defaults.h"
#include "rl/sarsa_deciders.h"
#include "transfer/cmac_weight_transfer.h"
#include "transfer/decider_learning.h"
#include "util/errors.h"
#include "util/seed_streams.h"

namespace game {

namespace fs = std::filesystem;

namespace {

using keepaway_methods::kCmacWeights;
using keepaway_methods::kRandomWeights;
constexpr std::size_t kJumpStartEpisodes = 100;

// The windowed mean episode (the last `window` episodes, fewer at the start) at every multiple
// of `step` simulated hours the trial reached: Figure 4's curve of one trial.
std::pair<std::vector<double>, std::vector<double>> sampled_curve(const DeciderLearningResult& r, int window, double step) {
  std::vector<double> hours, seconds;
  double sum = 0;
  double next = step;
  for (std::size_t i = 0; i < r.seconds.size(); ++i) {
    sum += r.seconds[i];
    if (i >= static_cast<std::size_t>(window)) sum -= r.seconds[i - static_cast<std::size_t>(window)];
    const std::size_t n = std::min(i + 1, static_cast<std::size_t>(window));
    while (r.sim_hours[i] >= next) {
      hours.push_back(next);
      seconds.push_back(sum / static_cast<double>(n));
      next += step;
    }
  }
  return {hours, seconds};
}

}  // namespace

KeepawayDomain::KeepawayDomain(KeepawayExperimentConfig config) : config_(std::move(config)) {}

void KeepawayDomain::make_source(const fs::path& dataset, const fs::path& agent_file, const ExperimentProgress& progress) {
  auto process = make_decision_process(config_.source_env);
  const auto d = learning_defaults(process->spec());
  SarsaDeciders keepers(*process, d.tile_coding, d.sarsa, config_.shared_weights, derive_seed(config_.seed, kAgentStream));
  const CollectionPlan plan{0, config_.source_hours, config_.seed, parse_transition_kind(config_.transition), "train"};
  const std::string stage =
      fmt::format("source: {} keepers learning for {:g} simulated hours while recorded", config_.source_env, config_.source_hours);
  progress(stage, 0, 1);
  const TransitionDataset data = collect(*process, keepers, plan, [&](int episode, long tuples) {
    if (episode % 500 == 0) progress(fmt::format("{} (episode {}, {} tuples)", stage, episode, tuples), 0, 1);
  });
  save_agents(agent_file.string(), keepers.weight_sets(), {data.task, config_.seed, data.episodes});
  save_dataset(dataset.string(), data);
}

std::optional<TargetExploration> KeepawayDomain::target_exploration() const {
  const CollectionPlan plan{config_.target_episodes, 0.0, derive_seed(config_.seed, seed_streams::kTargetExploration),
                            parse_transition_kind(config_.transition), "random"};
  return TargetExploration{[env = config_.target_env] { return make_decision_process(env); }, plan,
                           fmt::format("target: {} random episodes of {}", config_.target_episodes, config_.target_env)};
}

TrainerOptions KeepawayDomain::models_options() const {
  return {config_.grid, config_.folds, config_.test_fraction, derive_seed(config_.seed, seed_streams::kModels), true};
}

std::vector<SearchPlan> KeepawayDomain::searches() const { return search_plans(config_.searchers, config_.search_trials, config_.search_fes); }

std::vector<TransferAgent> KeepawayDomain::prepare_agents(const ExperimentData& data, const ExperimentOptions&, const ExperimentProgress&) {
  const TaskSpec& source_task = data.source.task;
  const TaskSpec& target_task = data.models.bank.task();
  const IntertaskMapping hand = hand_coded_mapping(source_task, target_task);
  const nlohmann::json settings = agent_settings();
  const nlohmann::json cmac = method_settings();
  agents_ = {{"no-transfer", "none", std::nullopt, {}, 0, settings}, {"hand-coded", kCmacWeights, hand, {}, data.fitness.fitness(hand), settings}};
  agents_.back().method_settings = cmac;
  std::vector<std::string> searchers;
  for (const auto& plan : data.plans) searchers.push_back(plan.name);
  add_search_agents(agents_, 2, data, searchers, kCmacWeights, settings, cmac);
  if (config_.trial_agents) add_trial_mapping_agents(agents_, data, searchers, kCmacWeights, settings, cmac);
  agents_.push_back({"random-weights", kRandomWeights, std::nullopt, {}, 0, settings});
  agents_.back().method_settings = cmac;
  load_source(data);
  return agents_;
}

nlohmann::json KeepawayDomain::method_settings() const {
  return {{"cmac_transfer", config_.cmac_transfer}, {"weight_scale", config_.weight_scale}};
}

nlohmann::json KeepawayDomain::agent_settings() const {
  return {{"weight_scale", config_.weight_scale}, {"shared_weights", config_.shared_weights}, {"cmac_transfer", config_.cmac_transfer}};
}

void KeepawayDomain::load_source(const ExperimentData& data) {
  source_agent_ = std::make_shared<const LoadedAgent>(load_agent((data.out / source_agent_file()).string()));
  if (source_agent_->info.task != data.source.task)
    throw IoError(fmt::format("{}: the source agent's task is not the source dataset's ({})", (data.out / source_agent_file()).string(),
                              source_agent_->info.task.difference(data.source.task)));
}

std::vector<TransferAgent> KeepawayDomain::prepare_mapping_agents(const ExperimentData& data, std::vector<TransferAgent> candidates) {
  for (TransferAgent& agent : candidates) {
    agent.method = kCmacWeights;
    agent.settings = agent_settings();
    agent.method_settings = method_settings();
  }
  agents_ = candidates;
  load_source(data);
  return candidates;
}

nlohmann::json KeepawayDomain::run_trial(std::size_t a, int trial, std::uint64_t seed) const {
  const TransferAgent& agent = agents_[a];
  const std::unique_ptr<DecisionProcess> task = make_decision_process(config_.target_env);
  const LearningDefaults d = learning_defaults(task->spec());
  SarsaDeciders keepers(*task, d.tile_coding, d.sarsa, config_.shared_weights, derive_seed(seed, kAgentStream));
  agent.start_for(trial, source_agent_, task->spec())->apply(keepers.mutable_weight_sets(), seed);
  DeciderLearningSpec spec;
  spec.hours = config_.max_hours;
  spec.threshold_seconds = config_.threshold_seconds;
  spec.window = config_.threshold_window;
  const DeciderLearningResult r = learn_deciders(*task, keepers, spec, seed);
  const auto [curve_hours, curve_seconds] = sampled_curve(r, config_.threshold_window, config_.curve_step_hours);
  const std::size_t n = r.seconds.size();
  return {{"hours_to_threshold", r.hours_to_threshold ? nlohmann::json(*r.hours_to_threshold) : nlohmann::json(nullptr)},
          // Never reached: all the hours it ran (a lower bound), as Mountain Car counts steps.
          {"hours", r.hours_to_threshold.value_or(r.simulated_hours())},
          {"episodes", n},
          {"jump_start_seconds", r.mean_seconds(0, std::min(n, kJumpStartEpisodes))},
          {"final_window_seconds", r.mean_seconds(n > static_cast<std::size_t>(config_.threshold_window) ? n - config_.threshold_window : 0, n)},
          {"curve_hours", curve_hours},
          {"curve_seconds", curve_seconds}};
}

std::string KeepawayDomain::trial_problem(const nlohmann::json& trial) const {
  // As run_trial writes them: simulated hours and episode seconds, none negative, the hours
  // within the trial's budget, a curve of as many hours as seconds.
  const double hours = config_.max_hours * 2 + 1;  // the budget, and the last episode begun within it
  const std::string problem = record::first(
      record::number(trial, "hours_to_threshold", 0, hours, true), record::number(trial, "hours", 0, hours), record::integer(trial, "episodes", 0, 1e12),
      record::number(trial, "jump_start_seconds", 0, 1e9), record::number(trial, "final_window_seconds", 0, 1e9),
      record::numbers(trial, "curve_hours", 0, hours), record::numbers(trial, "curve_seconds", 0, 1e9));
  if (!problem.empty()) return problem;
  if (trial.at("curve_hours").size() != trial.at("curve_seconds").size()) return "'curve_hours' and 'curve_seconds' differ in length";
  return "";
}

}  // namespace game
