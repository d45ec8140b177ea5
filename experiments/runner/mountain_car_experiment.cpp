#include "experiments/runner/mountain_car_experiment.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "data/collect.h"
#include "data/dataset_file.h"
#include "envs/registry.h"
#include "experiments/runner/parallel_jobs.h"
#include "fitness/mapped_fitness.h"
#include "fitness/search_trials.h"
#include "models/bank_file.h"
#include "models/transition_trainer.h"
#include "rl/agent_file.h"
#include "rl/episode_runner.h"
#include "rl/learning_defaults.h"
#include "search/master_search.h"
#include "search/rmhc_search.h"
#include "stats/curve_shape.h"
#include "stats/rank_sum.h"
#include "stats/summary.h"
#include "transfer/blended_q_value_reuse.h"
#include "transfer/q_value_reuse.h"
#include "transfer/sarsa_tuning.h"
#include "transfer/target_learning.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/seed_streams.h"

namespace game {

namespace fs = std::filesystem;

namespace {

constexpr const char* kExperimentName = "mountain-car";

// One target agent of the transfer trials: no transfer (no mapping), Q-value reuse through a
// mapping, or MASTER's blend (the mapping's state genes, every source action weighted).
struct TransferAgent {
  std::string name;
  std::optional<IntertaskMapping> mapping;
  std::vector<std::vector<double>> blend;  // [target action][source action]; empty: plain reuse
  std::vector<std::string> found_by;
  double fitness = 0;
  SarsaSettings sarsa;          // the settings its trials use
  nlohmann::json tuning = nullptr;  // its tuning grid, when tuned

  std::string method() const { return !mapping ? "none" : blend.empty() ? "q-value reuse" : "master blend"; }
};

nlohmann::json sarsa_json(const SarsaSettings& s) { return {{"alpha", s.alpha}, {"lambda", s.lambda}, {"epsilon", s.epsilon}}; }

nlohmann::json read_json(const fs::path& path) {
  try {
    return nlohmann::json::parse(read_file(path.string()));
  } catch (const nlohmann::json::exception& e) {
    throw IoError(fmt::format("{}: not valid JSON ({})", path.string(), e.what()));
  }
}

void write_json(const fs::path& path, const nlohmann::json& j) { write_file_atomically(path.string(), j.dump(2) + "\n"); }

// The folder belongs to this experiment and config, or is new; otherwise refuse.
void claim_folder(const fs::path& out, const nlohmann::json& identity, const ExperimentOptions& options) {
  const fs::path marker = out / "experiment.json";
  if (fs::exists(marker)) {
    const nlohmann::json existing = read_json(marker);
    const bool same = existing == identity;
    if (options.force) {
      for (const auto& entry : fs::directory_iterator(out)) fs::remove_all(entry.path());
    } else if (!same) {
      throw InputError(fmt::format("{}: holds the results of another experiment or config (see {}); use another --out, or --force to replace them",
                                   out.string(), marker.string()));
    } else if (!options.resume) {
      throw InputError(fmt::format("{}: holds results of this experiment already; --resume to go on, --force to start over", out.string()));
    }
  } else if (fs::exists(out) && !fs::is_empty(out) && !options.force) {
    throw InputError(fmt::format("{}: is not empty and holds no experiment.json; use another --out, or --force", out.string()));
  }
  fs::create_directories(out / "search");
  fs::create_directories(out / "tuning");
  fs::create_directories(out / "transfer");
  write_json(marker, identity);
}

nlohmann::json search_stage(const fs::path& out, const std::string& algorithm, const Searcher& searcher, const TransitionBank& bank,
                            const TransitionDataset& source, int trials, long fes, std::uint64_t seed) {
  const fs::path file = out / "search" / (algorithm + ".json");
  if (fs::exists(file)) return read_json(file);
  nlohmann::json result = run_search_trials(searcher, bank, source, trials, fes, seed);
  write_json(file, result);
  return result;
}

// The best trial of a search: the fittest (the first of equals).
const nlohmann::json& best_trial(const nlohmann::json& search) {
  const nlohmann::json* best = nullptr;
  for (const auto& t : search["trials"])
    if (!best || t["fitness"].get<double>() > (*best)["fitness"].get<double>()) best = &t;
  return *best;
}

IntertaskMapping mapping_of(const nlohmann::json& trial) {
  return {trial["state"].get<std::vector<int>>(), trial["action"].get<std::vector<int>>()};
}

// MASTER's single action scores of its best state mapping, as its search file records them.
std::vector<std::vector<double>> master_scores(const nlohmann::json& master, const fs::path& file) {
  const nlohmann::json& trial = best_trial(master);
  if (!trial.contains("action_scores"))
    throw IoError(fmt::format("{}: MASTER's trial has no 'action_scores' (written by an older version; rerun with --force)", file.string()));
  return trial["action_scores"].get<std::vector<std::vector<double>>>();
}

// What identifies an agent's runs: a trial or tuning file of another agent is redone.
nlohmann::json agent_identity(const TransferAgent& agent) {
  return {{"agent", agent.name},
          {"method", agent.method()},
          {"mapping", agent.mapping ? nlohmann::json(agent.mapping->id()) : nlohmann::json(nullptr)},
          {"blend", agent.blend}};
}

QPrior prior_of(const TransferAgent& agent, const std::shared_ptr<const SarsaLambda>& source, const TaskSpec& source_task,
                const TaskSpec& target_task) {
  if (!agent.mapping) return {};
  if (agent.blend.empty())
    return QValueReuse::as_prior(std::make_shared<const QValueReuse>(source, source_task, target_task, *agent.mapping));
  return BlendedQValueReuse::as_prior(
      std::make_shared<const BlendedQValueReuse>(source, source_task, target_task, agent.mapping->state, agent.blend));
}

nlohmann::json trial_json(const TransferAgent& agent, int trial, std::uint64_t seed, const TargetLearningResult& r) {
  nlohmann::json j = agent_identity(agent);
  j.update({{"trial", trial},
            {"seed", seed},
            {"sarsa", sarsa_json(agent.sarsa)},
            {"episodes_to_threshold", r.episodes_to_threshold ? nlohmann::json(*r.episodes_to_threshold) : nlohmann::json(nullptr)},
            {"steps_to_threshold", r.steps_to_threshold},
            {"steps", r.steps}});
  return j;
}

bool trial_done(const fs::path& file, const TransferAgent& agent, int trial, std::uint64_t seed) {
  if (!fs::exists(file)) return false;
  try {
    const nlohmann::json j = nlohmann::json::parse(read_file(file.string()));
    const nlohmann::json identity = agent_identity(agent);  // named: items() of a temporary would dangle
    for (const auto& [key, value] : identity.items())
      if (j.at(key) != value) return false;
    return j.at("trial") == trial && j.at("seed") == seed && j.at("sarsa") == sarsa_json(agent.sarsa);
  } catch (const std::exception&) {
    return false;  // unreadable: run it again
  }
}

// The grid of one agent, on the tuning seeds, around `base.sarsa` (the agent's untuned settings:
// an empty epsilon list keeps theirs); read back when a run resumes.
nlohmann::json tune_agent(const fs::path& file, const TransferAgent& agent, const SarsaGrid& grid, const std::vector<std::uint64_t>& seeds,
                          const TargetLearningSpec& base, const QPrior& prior, int threads, const ExperimentProgress& report) {
  nlohmann::json identity = agent_identity(agent);
  identity.update({{"seeds", seeds}, {"episodes", grid.episodes}, {"base", sarsa_json(base.sarsa)},
                   {"grid", {{"alpha", grid.alpha}, {"lambda", grid.lambda}, {"epsilon", grid.epsilon}}}});
  if (fs::exists(file)) {
    try {
      const nlohmann::json j = read_json(file);
      if (j.at("identity") == identity) return j;
    } catch (const std::exception&) {
    }
  }
  // Each (setting, seed): `episodes` episodes of learning, no stop at the threshold.
  const long jobs = static_cast<long>(grid_settings(base.sarsa, grid).size() * seeds.size());
  std::atomic<long> done{0};
  std::mutex report_mutex;
  const SettingScore score = [&](const SarsaSettings& settings, std::uint64_t seed) {
    auto env = make_environment("mc3d");
    TargetLearningSpec spec = base;
    spec.sarsa = settings;
    spec.min_episodes = spec.max_episodes = grid.episodes;
    const TargetLearningResult r = learn_target(*env, spec, prior, seed);
    double total = 0;
    for (int steps : r.steps) total += steps;
    const long finished = ++done;
    if (report) {
      std::lock_guard<std::mutex> lock(report_mutex);
      report("tuning: " + agent.name, finished, jobs);
    }
    return total / static_cast<double>(r.steps.size());
  };
  const TuningResult result = tune_sarsa(base.sarsa, grid, seeds, score, [&](std::size_t count, const std::function<void(std::size_t)>& job) {
    run_parallel_jobs(count, threads, job);
  });
  nlohmann::json table = nlohmann::json::array();
  for (const GridPoint& p : result.points) {
    nlohmann::json row = sarsa_json(p.settings);
    row.update({{"mean_steps", p.mean}, {"per_seed", p.scores}});
    table.push_back(row);
  }
  const nlohmann::json j = {{"identity", identity}, {"table", table}, {"best", result.best},
                            {"best_sarsa", sarsa_json(result.points[result.best].settings)}};
  write_json(file, j);
  return j;
}

SarsaSettings settings_from(const nlohmann::json& j, SarsaSettings base) {
  base.alpha = j.at("alpha").get<double>();
  base.lambda = j.at("lambda").get<double>();
  base.epsilon = j.at("epsilon").get<double>();
  return base;
}

}  // namespace

nlohmann::json run_mountain_car_experiment(const MountainCarExperimentConfig& config, const ExperimentOptions& options,
                                           const ExperimentProgress& progress) {
  const fs::path out(options.out);
  claim_folder(out, {{"experiment", kExperimentName}, {"config", config.to_json()}}, options);
  auto report = [&](const std::string& stage, long done, long total) {
    if (progress) progress(stage, done, total);
  };

  // 1-2. Datasets and the source agent.
  auto source_env = make_environment("mc2d");
  auto target_env = make_environment("mc3d");
  const fs::path source_file = out / "d_source.pt", agent_file = out / "mc2d.agent", target_file = out / "d_target.pt";
  if (!fs::exists(source_file) || !fs::exists(agent_file)) {
    report("source: training MC2D while recording", 0, 1);
    const auto d = learning_defaults(source_env->spec());
    SarsaLambda agent(std::shared_ptr<const TileCoder>(make_tile_coder(d.tile_coding)), source_env->num_actions(), d.sarsa,
                      derive_seed(config.seed, kAgentStream));
    const TransitionDataset data = collect_with_agent(*source_env, agent, config.source_episodes, config.seed);
    save_agent(agent_file.string(), agent, {source_env->spec(), config.seed, config.source_episodes});
    save_dataset(source_file.string(), data);
  }
  if (!fs::exists(target_file)) {
    report("target: exploring MC3D", 0, 1);
    save_dataset(target_file.string(), collect_random(*target_env, config.target_exploration_episodes, derive_seed(config.seed, seed_streams::kTargetExploration)));
  }
  const TransitionDataset source_data = load_dataset(source_file.string());
  const TransitionDataset target_data = load_dataset(target_file.string());

  // 3. The target's transition networks.
  const fs::path models_file = out / "models.pt";
  if (!fs::exists(models_file)) {
    TrainerOptions trainer{config.grid, config.folds, config.test_fraction, derive_seed(config.seed, seed_streams::kModels), true};
    const TrainedBank trained = train_transition_bank(target_data, trainer, [&](const std::string& stage, double done) {
      report("models: " + stage, static_cast<long>(1000 * done), 1000);
    });
    write_json(out / "models.report.json", trained.report);
    save_bank(models_file.string(), trained.bank, trained.report);
  }
  const LoadedBank models = load_bank(models_file.string());
  const TaskSpec& source_task = source_data.task;
  const TaskSpec& target_task = models.bank.task();

  // 4. The searches.
  report("search", 0, 3);
  const std::uint64_t search_seed = derive_seed(config.seed, seed_streams::kSearch);
  std::map<std::string, nlohmann::json> searches;
  searches["game"] = search_stage(out, "game", GameSearch(config.game), models.bank, source_data, config.search_trials, config.search_fes, search_seed);
  searches["rmhc"] = search_stage(out, "rmhc", RmhcSearch(), models.bank, source_data, config.search_trials, config.search_fes, search_seed);
  searches["master"] = search_stage(out, "master", MasterSearch(), models.bank, source_data, 1, config.search_fes, search_seed);
  MappedFitness fitness(models.bank, source_data);
  const IntertaskMapping hand = hand_coded_mountain_car_mapping(source_task, target_task);

  // 5. The agents. GAME and GAME-RMHC agents with the same mapping are one agent (their trials
  // would be identical); MASTER's blend is never merged: it is another transfer method.
  const auto target_defaults = learning_defaults(target_task);
  std::vector<TransferAgent> agents{{"no-transfer", std::nullopt, {}, {}, 0, target_defaults.sarsa},
                                    {"hand-coded", hand, {}, {}, fitness.fitness(hand), config.transfer_sarsa}};
  for (const char* algorithm : {"game", "rmhc"}) {
    const nlohmann::json& best = best_trial(searches[algorithm]);
    const IntertaskMapping mapping = mapping_of(best);
    auto same = std::find_if(agents.begin() + 2, agents.end(), [&](const TransferAgent& a) { return *a.mapping == mapping; });
    if (same == agents.end()) agents.push_back({algorithm, mapping, {}, {algorithm}, best["fitness"].get<double>(), config.transfer_sarsa});
    else {
      same->found_by.push_back(algorithm);
      same->name += std::string("+") + algorithm;
    }
  }
  const nlohmann::json& master_best = best_trial(searches["master"]);
  const std::vector<std::vector<double>> master_single = master_scores(searches["master"], out / "search" / "master.json");
  agents.push_back({"master-blend", mapping_of(master_best), inverse_mse_weights(master_single), {"master"},
                    master_best["fitness"].get<double>(), config.transfer_sarsa});
  LoadedAgent source_agent = load_agent(agent_file.string());
  const std::shared_ptr<const SarsaLambda> frozen_source(std::move(source_agent.agent));
  auto trial_seed = [&](int trial) { return config.seed + static_cast<std::uint64_t>(trial); };

  // 6. Tuning: every agent through the grid on seeds no trial uses; transfer agents take the
  // best setting, no transfer keeps the paper's (its grid shows whether they still win here).
  const TargetLearningSpec base_learning{target_defaults.tile_coding, target_defaults.sarsa, config.threshold_steps, config.threshold_window,
                                         config.curve_episodes, config.max_episodes};
  if (config.tuning) {
    std::vector<std::uint64_t> trial_seeds;
    for (int t = 0; t < config.transfer_trials; ++t) trial_seeds.push_back(trial_seed(t));
    const std::vector<std::uint64_t> seeds = tuning_seeds(config.seed, config.tuning->seeds, trial_seeds);
    for (TransferAgent& agent : agents) {
      report("tuning: " + agent.name, 0, 1);
      TargetLearningSpec around = base_learning;
      around.sarsa = agent.sarsa;
      agent.tuning = tune_agent(out / "tuning" / (agent.name + ".json"), agent, *config.tuning, seeds, around,
                                prior_of(agent, frozen_source, source_task, target_task), options.threads, progress);
      if (agent.mapping) agent.sarsa = settings_from(agent.tuning["best_sarsa"], agent.sarsa);
    }
  }

  // 7. Transfer trials.
  struct Job {
    std::size_t agent;
    int trial;
  };
  std::vector<Job> jobs;
  for (std::size_t a = 0; a < agents.size(); ++a) {
    fs::create_directories(out / "transfer" / agents[a].name);
    for (int t = 0; t < config.transfer_trials; ++t) jobs.push_back({a, t});
  }
  auto trial_file = [&](const Job& job) { return out / "transfer" / agents[job.agent].name / fmt::format("trial-{:03d}.json", job.trial); };
  std::vector<QPrior> priors;
  for (const auto& agent : agents) priors.push_back(prior_of(agent, frozen_source, source_task, target_task));
  std::atomic<long> finished{0};
  std::mutex report_mutex;
  run_parallel_jobs(jobs.size(), options.threads, [&](std::size_t index) {
    const Job& job = jobs[index];
    const TransferAgent& agent = agents[job.agent];
    const std::uint64_t seed = trial_seed(job.trial);
    if (!trial_done(trial_file(job), agent, job.trial, seed)) {
      TargetLearningSpec learning = base_learning;
      learning.sarsa = agent.sarsa;
      auto env = make_environment("mc3d");
      write_json(trial_file(job), trial_json(agent, job.trial, seed, learn_target(*env, learning, priors[job.agent], seed)));
    }
    const long done = ++finished;
    std::lock_guard<std::mutex> lock(report_mutex);
    report("transfer: " + agent.name, done, static_cast<long>(jobs.size()));
  });

  // 8. Summary: Table I, time to threshold, rank-sum tests, hypotheses.
  nlohmann::json table = nlohmann::json::array();
  for (const char* algorithm : {"game", "rmhc", "master"}) {
    const auto& trials = searches[algorithm]["trials"];
    std::vector<double> fes, comparisons;
    double best_fitness = 0;
    for (const auto& t : trials) {
      fes.push_back(t["fes_to_best"].get<double>());
      comparisons.push_back(t["comparisons_to_best"].get<double>());
      best_fitness = std::max(best_fitness, t["fitness"].get<double>());
    }
    table.push_back({{"algorithm", algorithm},
                     {"trials", trials.size()},
                     {"mean_fes_to_best", summarize(fes).mean},
                     {"mean_comparisons_to_best", summarize(comparisons).mean},
                     {"best_fitness", best_fitness}});
  }
  double overall_best = 0;
  for (const auto& row : table) overall_best = std::max(overall_best, row["best_fitness"].get<double>());
  for (auto& row : table) {
    int found = 0;
    for (const auto& t : searches[row["algorithm"].get<std::string>()]["trials"]) found += std::abs(t["fitness"].get<double>() - overall_best) < 1e-12;
    row["found_best"] = found;
  }
  // MASTER's score as the paper reports it: the mean of its best state mapping's single action
  // scores, beside the fitness of the mapping it assembles from them.
  const double master_score = master_best["mean_action_score"].get<double>();
  table[2]["master_score"] = master_score;
  table[2]["assembled_fitness"] = table[2]["best_fitness"];

  // Time to threshold in environment steps (the steps of every episode until the moving
  // average first reaches the threshold): episodes alone saturate at the window size once
  // transfer makes the first episodes short. A trial that never reaches it counts with all of
  // its steps (a lower bound) and is reported apart.
  std::map<std::string, std::vector<double>> times;
  nlohmann::json transfer = nlohmann::json::array();
  for (std::size_t a = 0; a < agents.size(); ++a) {
    std::vector<double> episodes;
    std::vector<std::vector<int>> curves;
    int never = 0;
    for (int t = 0; t < config.transfer_trials; ++t) {
      const nlohmann::json j = read_json(trial_file({a, t}));
      times[agents[a].name].push_back(j["steps_to_threshold"].get<double>());
      if (j["episodes_to_threshold"].is_null()) ++never;
      else episodes.push_back(j["episodes_to_threshold"].get<double>());
      curves.push_back(j["steps"].get<std::vector<int>>());
    }
    // The mean curve over the episodes every trial ran, and whether it keeps falling.
    std::size_t length = curves.front().size();
    for (const auto& c : curves) length = std::min(length, c.size());
    std::vector<double> mean_curve(length, 0.0);
    for (const auto& c : curves)
      for (std::size_t i = 0; i < length; ++i) mean_curve[i] += c[i] / static_cast<double>(curves.size());
    nlohmann::json shapes = nlohmann::json::array();
    for (std::size_t horizon : {std::size_t{100}, static_cast<std::size_t>(config.curve_episodes)}) {
      const auto window = static_cast<std::size_t>(config.threshold_window);
      if (std::min(horizon, length) < window || (!shapes.empty() && shapes.back()["episodes"] == std::min(horizon, length) / window * window)) continue;
      const CurveShape shape = curve_shape(mean_curve, window, horizon);
      shapes.push_back({{"episodes", shape.episodes}, {"block", shape.block}, {"first", shape.first}, {"last", shape.last},
                        {"worst", shape.worst}, {"worst_block", shape.worst_block}, {"falls", shape.falls}});
    }
    const SampleSummary s = summarize(times[agents[a].name]);
    const SampleSummary e = summarize(episodes);
    transfer.push_back({{"agent", agents[a].name},
                        {"method", agents[a].method()},
                        {"mapping", agents[a].mapping ? nlohmann::json(describe(*agents[a].mapping, source_task, target_task)) : nlohmann::json(nullptr)},
                        {"genes", agents[a].mapping ? nlohmann::json(agents[a].mapping->id()) : nlohmann::json(nullptr)},
                        {"blend_weights", agents[a].blend},
                        {"offline_fitness", agents[a].mapping ? nlohmann::json(agents[a].fitness) : nlohmann::json(nullptr)},
                        {"found_by", agents[a].found_by},
                        {"sarsa", sarsa_json(agents[a].sarsa)},
                        {"tuning", agents[a].tuning.is_null() ? nlohmann::json(nullptr) : agents[a].tuning["table"]},
                        {"tuning_best", agents[a].tuning.is_null() ? nlohmann::json(nullptr) : agents[a].tuning["best_sarsa"]},
                        {"curve_shape", shapes},
                        {"trials", config.transfer_trials},
                        {"never_reached", never},
                        {"mean_steps", s.mean},
                        {"median_steps", s.median},
                        {"q1_steps", s.q1},
                        {"q3_steps", s.q3},
                        {"mean_episodes", e.mean},
                        {"median_episodes", e.median}});
  }
  nlohmann::json tests = nlohmann::json::array();
  auto test = [&](const std::string& hypothesis, const std::string& a, const std::string& b, const std::string& claim = "") {
    const RankSumResult r = rank_sum_test(times[a], times[b]);
    const double median_a = summarize(times[a]).median, median_b = summarize(times[b]).median;
    tests.push_back({{"hypothesis", hypothesis}, {"claim", claim}, {"a", a}, {"b", b}, {"u", r.u}, {"p", r.p}, {"method", r.method},
                     {"median_a", median_a}, {"median_b", median_b}, {"a_faster_significantly", r.p < 0.05 && median_a < median_b},
                     {"a_slower_significantly", r.p < 0.05 && median_a > median_b}});
    return tests.back();
  };
  auto agent_of = [&](const std::string& algorithm) -> const TransferAgent& {
    return *std::find_if(agents.begin(), agents.end(), [&](const TransferAgent& x) {
      return std::find(x.found_by.begin(), x.found_by.end(), algorithm) != x.found_by.end();
    });
  };
  bool h3 = true, h4 = true;
  for (std::size_t a = 1; a < agents.size(); ++a)
    h3 &= test("H3", agents[a].name, "no-transfer", "faster than no transfer")["a_faster_significantly"].get<bool>();
  // H4 in the paper's words: GAME's agent takes at most as long as MASTER's, and GAME-RMHC's at
  // least as long as either (neither claim refuted by a significant difference the other way).
  // Where GAME and GAME-RMHC share an agent, that pair is one sample and is not tested.
  const std::string game_agent = agent_of("game").name, rmhc_agent = agent_of("rmhc").name, master_agent = agent_of("master").name;
  std::vector<std::string> h4_evidence;
  auto h4_claim = [&](const std::string& a, const std::string& b, const std::string& claim, const char* refuted_by) {
    const nlohmann::json row = test("H4", a, b, claim);
    const bool holds = !row[refuted_by].get<bool>();
    h4 &= holds;
    h4_evidence.push_back(fmt::format("{}: {} (median steps {:g} vs {:g}, p = {:.3g})", claim, holds ? "holds" : "refuted",
                                      row["median_a"].get<double>(), row["median_b"].get<double>(), row["p"].get<double>()));
  };
  h4_claim(game_agent, master_agent, "GAME's agent takes at most as long as MASTER's", "a_slower_significantly");
  if (rmhc_agent != game_agent) h4_claim(rmhc_agent, game_agent, "GAME-RMHC's agent takes at least as long as GAME's", "a_faster_significantly");
  else h4_evidence.push_back("GAME-RMHC's agent takes at least as long as GAME's: the same mapping, one agent");
  h4_claim(rmhc_agent, master_agent, "GAME-RMHC's agent takes at least as long as MASTER's", "a_faster_significantly");
  // Beside the paper: each found mapping against the hand-coded one, which the paper found first.
  for (std::size_t a = 2; a < agents.size(); ++a) test("vs hand-coded", agents[a].name, "hand-coded", "beside the paper: the hand-coded mapping came first");
  // H5: does the offline fitness order the mappings as their transfer benefit does? (Q-value
  // reuse agents only: the blend's transfer is not its mapping's.)
  std::vector<double> fitness_values, mean_times;
  for (std::size_t a = 1; a < agents.size(); ++a) {
    if (!agents[a].blend.empty()) continue;
    fitness_values.push_back(agents[a].fitness);
    mean_times.push_back(-summarize(times[agents[a].name]).mean);
  }
  const double rho = spearman(fitness_values, mean_times);
  const double game_best = table[0]["best_fitness"], master_assembled = table[2]["best_fitness"];
  const double hand_fitness = agents[1].fitness;
  const bool h1 = game_best >= master_score - 1e-12 && game_best >= hand_fitness;
  const bool h2 = table[0]["mean_fes_to_best"].get<double>() < table[2]["mean_fes_to_best"].get<double>() &&
                  table[1]["mean_fes_to_best"].get<double>() < table[2]["mean_fes_to_best"].get<double>();
  const nlohmann::json hypotheses = {
      {{"id", "H1"}, {"claim", "GAME finds a mapping at least as fit (offline) as MASTER's score and the hand-coded mapping"}, {"supported", h1},
       {"evidence", fmt::format("best fitness: GAME {:.6f}, MASTER's score (mean of its single action mappings, as the paper reports it) {:.6f}, "
                                "MASTER's assembled mapping {:.6f}, hand-coded {:.6f}",
                                game_best, master_score, master_assembled, hand_fitness)}},
      {{"id", "H2"}, {"claim", "GAME and GAME-RMHC find their best mapping with fewer FEs than MASTER"}, {"supported", h2},
       {"evidence", fmt::format("mean FEs to best: GAME {:.1f}, RMHC {:.1f}, MASTER {:.1f}", table[0]["mean_fes_to_best"].get<double>(),
                                table[1]["mean_fes_to_best"].get<double>(), table[2]["mean_fes_to_best"].get<double>())}},
      {{"id", "H3"}, {"claim", "every transfer agent reaches the threshold sooner than no transfer (rank-sum p < 0.05)"}, {"supported", h3},
       {"evidence", "see the H3 rows of the tests"}},
      {{"id", "H4"}, {"claim", "GAME's agent takes at most as long as MASTER's, and GAME-RMHC's at least as long as either "
                               "(no significant difference the other way, rank-sum p < 0.05)"},
       {"supported", h4}, {"evidence", fmt::format("{}", fmt::join(h4_evidence, "; "))}},
      {{"id", "H5"}, {"claim", "a higher offline fitness means faster transfer (Spearman rho > 0 between fitness and -time)"},
       {"supported", rho > 0}, {"evidence", fmt::format("Spearman rho = {:.3f} over {} Q-value reuse mappings", rho, fitness_values.size())}}};

  const nlohmann::json summary = {{"experiment", kExperimentName},
                                  {"config", config.to_json()},
                                  {"hand_coded_fitness", hand_fitness},
                                  {"master_score", master_score},
                                  {"table1", table},
                                  {"transfer", transfer},
                                  {"tests", tests},
                                  {"hypotheses", hypotheses},
                                  {"source_episodes_offset", config.source_episodes}};
  write_json(out / "summary.json", summary);

  if (!options.report_script.empty()) {
    report("report", 0, 1);
    const std::string command = fmt::format("/usr/bin/python3 '{}' '{}'", options.report_script, out.string());
    if (std::system(command.c_str()) != 0)
      throw IoError(fmt::format("{}: the report could not be drawn ({} failed; is python3-matplotlib installed?)", out.string(), command));
  }
  return summary;
}

}  // namespace game
