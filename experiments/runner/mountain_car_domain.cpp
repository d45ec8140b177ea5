#include "experiments/runner/mountain_car_domain.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "data/collect.h"
#include "data/dataset_file.h"
#include "distributed/cluster.h"
#include "envs/mdp_decision_process.h"
#include "envs/registry.h"
#include "experiments/runner/record_fields.h"
#include "experiments/runner/search_summary.h"
#include "experiments/runner/transfer_tests.h"
#include "rl/agent_file.h"
#include "rl/episode_runner.h"
#include "rl/learning_defaults.h"
#include "stats/curve_shape.h"
#include "stats/summary.h"
#include "transfer/blended_q_value_reuse.h"
#include "transfer/transfer_method.h"
#include "transfer/sarsa_tuning.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/seed_streams.h"

namespace game {

namespace fs = std::filesystem;

namespace {

constexpr const char* kSource = "mc2d";
constexpr const char* kTarget = "mc3d";

nlohmann::json sarsa_json(const SarsaSettings& s) { return {{"alpha", s.alpha}, {"lambda", s.lambda}, {"epsilon", s.epsilon}}; }

SarsaSettings settings_from(const nlohmann::json& j, SarsaSettings base) {
  base.alpha = j.at("alpha").get<double>();
  base.lambda = j.at("lambda").get<double>();
  base.epsilon = j.at("epsilon").get<double>();
  return base;
}

// MASTER's single action scores of its best state mapping, as its search file records them.
std::vector<std::vector<double>> master_scores(const nlohmann::json& master, const fs::path& file) {
  const nlohmann::json& trial = best_trial(master);
  if (!trial.contains("action_scores"))
    throw IoError(fmt::format("{}: MASTER's trial has no 'action_scores' (written by an older version; rerun with --force)", file.string()));
  return trial["action_scores"].get<std::vector<std::vector<double>>>();
}

// A tuning file's record: its identity, the grid's table of mean steps per setting (and per
// seed) from `scores` (setting-major, then seed) and the best setting as tune_sarsa picks it.
nlohmann::json tuning_record(const nlohmann::json& identity, const SarsaGrid& grid, const std::vector<SarsaSettings>& settings,
                             const std::vector<std::uint64_t>& seeds, const SarsaSettings& base, const std::vector<double>& scores) {
  // The grid's scores, looked up by setting and seed (tune_sarsa asks for each once).
  const SettingScore score = [&](const SarsaSettings& s, std::uint64_t seed) {
    for (std::size_t k = 0; k < settings.size(); ++k)
      if (sarsa_json(settings[k]) == sarsa_json(s))
        for (std::size_t i = 0; i < seeds.size(); ++i)
          if (seeds[i] == seed) return scores[k * seeds.size() + i];
    throw ProgrammingError("tune_agent: tune_sarsa asked for a setting or seed outside its grid");
  };
  const TuningResult result = tune_sarsa(base, grid, seeds, score);
  nlohmann::json table = nlohmann::json::array();
  for (const GridPoint& p : result.points) {
    nlohmann::json row = sarsa_json(p.settings);
    row.update({{"mean_steps", p.mean}, {"per_seed", p.scores}});
    table.push_back(row);
  }
  return {{"identity", identity}, {"table", table}, {"best", result.best}, {"best_sarsa", sarsa_json(result.points[result.best].settings)}};
}

// A tuning file read back: its per-seed scores, when the file is exactly the record they make
// (an edited best, setting or mean is not; the run then tunes again), else nullopt.
std::optional<std::vector<double>> known_scores(const nlohmann::json& file, const nlohmann::json& identity, const SarsaGrid& grid,
                                                const std::vector<SarsaSettings>& settings, const std::vector<std::uint64_t>& seeds,
                                                const SarsaSettings& base) {
  std::vector<double> scores;
  try {
    if (file.at("identity") != identity || file.at("table").size() != settings.size()) return std::nullopt;
    for (const auto& row : file.at("table")) {
      if (row.at("per_seed").size() != seeds.size()) return std::nullopt;
      for (const auto& v : row.at("per_seed")) {
        if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < 0) return std::nullopt;
        scores.push_back(v.get<double>());
      }
    }
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (tuning_record(identity, grid, settings, seeds, base, scores) != file) return std::nullopt;
  return scores;
}

// The grid of one agent, on the tuning seeds, around `base.sarsa` (the agent's untuned settings:
// an empty epsilon list keeps theirs); read back when a run resumes.
nlohmann::json tune_agent(const fs::path& file, const nlohmann::json& agent_identity, const std::string& agent_name, const SarsaGrid& grid,
                          const std::vector<std::uint64_t>& seeds, const TargetLearningSpec& base, const TargetStart* start, int threads,
                          const ExperimentProgress& report) {
  nlohmann::json identity = agent_identity;
  identity.update({{"seeds", seeds},
                   {"episodes", grid.episodes},
                   {"base", sarsa_json(base.sarsa)},
                   {"grid", {{"alpha", grid.alpha}, {"lambda", grid.lambda}, {"epsilon", grid.epsilon}}}});
  const std::vector<SarsaSettings> settings = grid_settings(base.sarsa, grid);
  // Every rank takes part: the root's file when it holds this grid, else the grid's runs over
  // every rank's threads; the root writes the file and every rank gets the same table.
  Cluster& ranks = world();
  nlohmann::json known;
  if (ranks.is_root() && fs::exists(file)) {
    nlohmann::json j;
    try {
      j = read_json(file);
    } catch (const std::exception&) {
    }
    if (known_scores(j, identity, grid, settings, seeds, base.sarsa)) {
      known = j;
    } else if (!j.is_null() && j.contains("identity") && j.at("identity") == identity) {
      std::fprintf(stderr, "game: note: %s: its table is not what its scores give (edited?); tuning %s again\n", file.string().c_str(),
                   agent_name.c_str());
    }
  }
  const std::string shared = ranks.broadcast(known.is_null() ? "" : known.dump());
  if (!shared.empty()) return nlohmann::json::parse(shared);
  // Each (setting, seed): `episodes` episodes of learning, no stop at the threshold.
  std::vector<std::size_t> runs(settings.size() * seeds.size());
  std::iota(runs.begin(), runs.end(), std::size_t{0});
  std::vector<double> scores(runs.size());
  long done = 0;
  ranks.run_jobs(
      runs, threads,
      [&](std::size_t run) {
        auto env = make_environment(kTarget);
        TargetLearningSpec spec = base;
        spec.sarsa = settings[run / seeds.size()];
        spec.min_episodes = spec.max_episodes = grid.episodes;
        const TargetLearningResult r = learn_target(*env, spec, start, seeds[run % seeds.size()]);
        double total = 0;
        for (int steps : r.steps) total += steps;
        return nlohmann::json(total / static_cast<double>(r.steps.size())).dump();
      },
      [&](std::size_t run, const std::string& score) {
        scores[run] = nlohmann::json::parse(score).get<double>();
        if (report) report("tuning: " + agent_name, ++done, static_cast<long>(runs.size()));
      });
  scores = nlohmann::json::parse(ranks.broadcast(nlohmann::json(scores).dump())).get<std::vector<double>>();
  const nlohmann::json j = tuning_record(identity, grid, settings, seeds, base.sarsa, scores);
  if (ranks.is_root()) write_json(file, j);
  return j;
}

}  // namespace

MountainCarDomain::MountainCarDomain(MountainCarExperimentConfig config) : config_(std::move(config)) {
  const auto d = learning_defaults(task_spec(kTarget));
  base_learning_ = {d.tile_coding, d.sarsa, config_.threshold_steps, config_.threshold_window, config_.curve_episodes, config_.max_episodes};
}

long double MountainCarDomain::dataset_bytes_bound() const {
  // At most max_steps tuples an episode.
  auto bound = [](long episodes, const std::string& task) {
    return game::dataset_bytes_bound(static_cast<long double>(episodes) * EnvironmentOptions{}.max_steps, task_spec(task).num_state_variables());
  };
  return bound(config_.source_episodes, kSource) + bound(config_.target_exploration_episodes, kTarget);
}

void MountainCarDomain::make_source(const fs::path& dataset, const fs::path& agent_file, const ExperimentProgress& progress) {
  progress("source: training MC2D while recording", 0, 1);
  auto env = make_environment(kSource);
  const auto d = learning_defaults(env->spec());
  SarsaLambda agent(std::shared_ptr<const TileCoder>(make_tile_coder(d.tile_coding)), env->num_actions(), d.sarsa,
                    derive_seed(config_.seed, kAgentStream));
  const TransitionDataset data = collect_with_agent(*env, agent, config_.source_episodes, config_.seed);
  save_agent(agent_file.string(), agent, {env->spec(), config_.seed, config_.source_episodes});
  save_dataset(dataset.string(), data);
}

std::optional<TargetExploration> MountainCarDomain::target_exploration() const {
  const CollectionPlan plan{config_.target_exploration_episodes, 0.0, derive_seed(config_.seed, seed_streams::kTargetExploration),
                            TransitionKind::Decision, "random"};
  return TargetExploration{[] { return std::make_unique<MdpDecisionProcess>(make_environment(kTarget)); }, plan, "target: exploring MC3D"};
}

TrainerOptions MountainCarDomain::models_options() const {
  return {config_.grid, config_.folds, config_.test_fraction, derive_seed(config_.seed, seed_streams::kModels), true};
}

std::vector<SearchPlan> MountainCarDomain::searches() const { return search_plans(config_.searchers, config_.search_trials, config_.search_fes); }

std::vector<TransferAgent> MountainCarDomain::prepare_agents(const ExperimentData& data, const ExperimentOptions& options,
                                                             const ExperimentProgress& progress) {
  const TaskSpec& source_task = data.source.task;
  const TaskSpec& target_task = data.models.bank.task();
  const IntertaskMapping hand = hand_coded_mapping(source_task, target_task);
  const nlohmann::json plain = {{"blend", nlohmann::json::array()}};
  std::vector<TransferAgent> agents{{"no-transfer", "none", std::nullopt, {}, 0, plain},
                                    {"hand-coded", "q-value reuse", hand, {}, data.fitness.fitness(hand), plain}};
  std::vector<std::string> searchers = searcher_list(config_.searchers);
  searchers.erase(std::find(searchers.begin(), searchers.end(), "master"));  // MASTER's agent is its blend, below
  add_search_agents(agents, 2, data, searchers, "q-value reuse", plain);
  // MASTER's blend is never merged with another agent: it is another transfer method.
  const nlohmann::json& master_best = best_trial(data.searches.at("master"));
  const auto weights = inverse_mse_weights(master_scores(data.searches.at("master"), data.out / "search" / "master.json"));
  agents.push_back({"master-blend", "master blend", mapping_of(master_best), {"master"}, master_best["fitness"].get<double>(), {{"blend", weights}}});
  agents.back().method_settings = {{"blend", weights}};

  const std::shared_ptr<const LoadedAgent> source = load_source(data);
  learners_.clear();
  for (const TransferAgent& agent : agents) {
    const auto blend = agent.settings["blend"].get<std::vector<std::vector<double>>>();
    learners_.push_back({blend, agent.mapping ? config_.transfer_sarsa : base_learning_.sarsa, agent.start_for(0, source, target_task)});
  }
  if (config_.tuning) tune(data, agents, options, progress);
  for (std::size_t a = 0; a < agents.size(); ++a) agents[a].settings["sarsa"] = sarsa_json(learners_[a].sarsa);
  return agents;
}

std::shared_ptr<const LoadedAgent> MountainCarDomain::load_source(const ExperimentData& data) const {
  return std::make_shared<const LoadedAgent>(load_agent((data.out / source_agent_file()).string()));
}

std::vector<TransferAgent> MountainCarDomain::prepare_mapping_agents(const ExperimentData& data, std::vector<TransferAgent> candidates) {
  const std::shared_ptr<const LoadedAgent> source = load_source(data);
  learners_.clear();
  for (TransferAgent& agent : candidates) {
    agent.method = value_transfer().method;
    agent.settings = {{"blend", nlohmann::json::array()}, {"sarsa", sarsa_json(config_.transfer_sarsa)}};
    learners_.push_back({{}, config_.transfer_sarsa, agent.start_for(0, source, data.models.bank.task())});
  }
  return candidates;
}

// Every agent through the grid on seeds no trial uses; transfer agents take the best setting,
// no transfer keeps the paper's (its grid shows whether they still win here).
void MountainCarDomain::tune(const ExperimentData& data, const std::vector<TransferAgent>& agents, const ExperimentOptions& options,
                             const ExperimentProgress& progress) {
  std::vector<std::uint64_t> trial_seeds;
  for (int t = 0; t < config_.transfer_trials; ++t) trial_seeds.push_back(trial_seed(t));
  const std::vector<std::uint64_t> seeds = tuning_seeds(config_.seed, config_.tuning->seeds, trial_seeds);
  if (world().is_root()) create_folder((data.out / "tuning").string());
  for (std::size_t a = 0; a < agents.size(); ++a) {
    Learner& learner = learners_[a];
    progress("tuning: " + agents[a].name, 0, 1);
    TargetLearningSpec around = base_learning_;
    around.sarsa = learner.sarsa;
    learner.tuning = tune_agent(data.out / "tuning" / (agents[a].name + ".json"), agents[a].identity(), agents[a].name, *config_.tuning, seeds,
                                around, learner.start.get(), options.threads, progress);
    if (agents[a].mapping) learner.sarsa = settings_from(learner.tuning["best_sarsa"], learner.sarsa);
  }
}

nlohmann::json MountainCarDomain::run_trial(std::size_t agent, int, std::uint64_t seed) const {
  TargetLearningSpec learning = base_learning_;
  learning.sarsa = learners_[agent].sarsa;
  auto env = make_environment(kTarget);
  const TargetLearningResult r = learn_target(*env, learning, learners_[agent].start.get(), seed);
  return {{"episodes_to_threshold", r.episodes_to_threshold ? nlohmann::json(*r.episodes_to_threshold) : nlohmann::json(nullptr)},
          {"steps_to_threshold", r.steps_to_threshold},
          {"steps", r.steps}};
}

std::string MountainCarDomain::trial_problem(const nlohmann::json& trial) const {
  // As run_trial writes them: the steps of each episode (each within the episode cap), and the
  // episodes and steps to the threshold (none when it was never reached: then all its steps).
  const std::string problem = record::first(record::integers(trial, "steps", 1, EnvironmentOptions{}.max_steps, 1),
                                            record::integer(trial, "episodes_to_threshold", 1, 1e9, true),
                                            record::integer(trial, "steps_to_threshold", 1, 1e15));
  if (!problem.empty()) return problem;
  long double total = 0;
  for (const auto& s : trial.at("steps")) total += s.get<long double>();
  if (trial.at("steps_to_threshold").get<long double>() > total) return "'steps_to_threshold' exceeds the steps of its episodes";
  if (!trial.at("episodes_to_threshold").is_null() && trial.at("episodes_to_threshold").get<std::size_t>() > trial.at("steps").size())
    return "'episodes_to_threshold' exceeds its episodes";
  return "";
}

}  // namespace game
