#include "experiments/runner/mountain_car_experiment.h"

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <thread>

#include <fmt/format.h>

#include "data/collect.h"
#include "data/dataset_file.h"
#include "envs/registry.h"
#include "fitness/mapped_fitness.h"
#include "fitness/search_trials.h"
#include "models/bank_file.h"
#include "models/transition_trainer.h"
#include "rl/agent_file.h"
#include "rl/episode_runner.h"
#include "rl/learning_defaults.h"
#include "search/master_search.h"
#include "search/rmhc_search.h"
#include "stats/rank_sum.h"
#include "stats/summary.h"
#include "transfer/q_value_reuse.h"
#include "transfer/target_learning.h"
#include "util/atomic_file.h"
#include "util/errors.h"

namespace game {

namespace fs = std::filesystem;

// ---------------------------------------------------------------- config

MountainCarExperimentConfig MountainCarExperimentConfig::from_json(const nlohmann::json& j, const std::string& origin) {
  if (!j.is_object()) throw InputError(fmt::format("{}: the config is a JSON object", origin));
  MountainCarExperimentConfig c;
  for (const auto& [key, value] : j.items()) {
    try {
      if (key == "seed") c.seed = value.get<std::uint64_t>();
      else if (key == "source_episodes") c.source_episodes = value.get<int>();
      else if (key == "target_exploration_episodes") c.target_exploration_episodes = value.get<int>();
      else if (key == "folds") c.folds = value.get<int>();
      else if (key == "test_fraction") c.test_fraction = value.get<double>();
      else if (key == "grid") {
        c.grid = grid_from_json(value, origin + ": grid");
        c.grid_json = value;
      } else if (key == "search_trials") c.search_trials = value.get<int>();
      else if (key == "search_fes") c.search_fes = value.get<long>();
      else if (key == "game") {
        for (const auto& [g, v] : value.items()) {
          if (g == "population") c.game.population = v.get<int>();
          else if (g == "crossover_rate") c.game.crossover_rate = v.get<double>();
          else if (g == "mutation_rate") c.game.mutation_rate = v.get<double>();
          else if (g == "crossover") c.game.crossover = parse_crossover(v.get<std::string>());
          else if (g == "tournament") c.game.tournament = v.get<int>();
          else if (g == "elite") c.game.elite = v.get<int>();
          else throw InputError(fmt::format("{}: unknown key 'game.{}'", origin, g));
        }
      } else if (key == "transfer_trials") c.transfer_trials = value.get<int>();
      else if (key == "threshold_steps") c.threshold_steps = value.get<double>();
      else if (key == "threshold_window") c.threshold_window = value.get<int>();
      else if (key == "curve_episodes") c.curve_episodes = value.get<int>();
      else if (key == "max_episodes") c.max_episodes = value.get<int>();
      else
        throw InputError(fmt::format("{}: unknown key '{}'", origin, key));
    } catch (const nlohmann::json::exception&) {
      throw InputError(fmt::format("{}: key '{}' has the wrong type: {}", origin, key, value.dump()));
    }
  }
  auto positive = [&](const char* key, double v) {
    if (!(v >= 1)) throw InputError(fmt::format("{}: {} must be >= 1, got {}", origin, key, v));
  };
  positive("source_episodes", c.source_episodes);
  positive("target_exploration_episodes", c.target_exploration_episodes);
  positive("search_trials", c.search_trials);
  positive("search_fes", static_cast<double>(c.search_fes));
  positive("transfer_trials", c.transfer_trials);
  positive("threshold_window", c.threshold_window);
  positive("max_episodes", c.max_episodes);
  if (c.curve_episodes < 0 || c.curve_episodes > c.max_episodes)
    throw InputError(fmt::format("{}: curve_episodes must be in 0..max_episodes, got {}", origin, c.curve_episodes));
  GameSearch check(c.game);  // validates the GA settings
  (void)check;
  return c;
}

nlohmann::json MountainCarExperimentConfig::to_json() const {
  return {{"seed", seed},
          {"source_episodes", source_episodes},
          {"target_exploration_episodes", target_exploration_episodes},
          {"folds", folds},
          {"test_fraction", test_fraction},
          {"grid", grid_json},
          {"search_trials", search_trials},
          {"search_fes", search_fes},
          {"game", GameSearch(game).settings_json()},
          {"transfer_trials", transfer_trials},
          {"threshold_steps", threshold_steps},
          {"threshold_window", threshold_window},
          {"curve_episodes", curve_episodes},
          {"max_episodes", max_episodes}};
}

// ---------------------------------------------------------------- stages

namespace {

constexpr const char* kExperimentName = "mountain-car";

struct TransferAgent {
  std::string name;
  std::optional<IntertaskMapping> mapping;
  std::vector<std::string> found_by;
  double fitness = 0;
};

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

// The best mapping of a search: the fittest trial's (the first of equals).
std::pair<IntertaskMapping, double> best_of(const nlohmann::json& search) {
  const nlohmann::json* best = nullptr;
  for (const auto& t : search["trials"])
    if (!best || t["fitness"].get<double>() > (*best)["fitness"].get<double>()) best = &t;
  return {{(*best)["state"].get<std::vector<int>>(), (*best)["action"].get<std::vector<int>>()}, (*best)["fitness"].get<double>()};
}

nlohmann::json trial_json(const TransferAgent& agent, int trial, std::uint64_t seed, const TargetLearningResult& r) {
  return {{"agent", agent.name},
          {"trial", trial},
          {"seed", seed},
          {"mapping", agent.mapping ? nlohmann::json(agent.mapping->id()) : nlohmann::json(nullptr)},
          {"episodes_to_threshold", r.episodes_to_threshold ? nlohmann::json(*r.episodes_to_threshold) : nlohmann::json(nullptr)},
          {"steps_to_threshold", r.steps_to_threshold},
          {"steps", r.steps}};
}

bool trial_done(const fs::path& file, const TransferAgent& agent, int trial, std::uint64_t seed) {
  if (!fs::exists(file)) return false;
  try {
    const nlohmann::json j = nlohmann::json::parse(read_file(file.string()));
    return j.at("agent") == agent.name && j.at("trial") == trial && j.at("seed") == seed &&
           j.at("mapping") == (agent.mapping ? nlohmann::json(agent.mapping->id()) : nlohmann::json(nullptr));
  } catch (const std::exception&) {
    return false;  // unreadable: run it again
  }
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
    save_dataset(target_file.string(), collect_random(*target_env, config.target_exploration_episodes, derive_seed(config.seed, 70)));
  }
  const TransitionDataset source_data = load_dataset(source_file.string());
  const TransitionDataset target_data = load_dataset(target_file.string());

  // 3. The target's transition networks.
  const fs::path models_file = out / "models.pt";
  if (!fs::exists(models_file)) {
    TrainerOptions trainer{config.grid, config.folds, config.test_fraction, derive_seed(config.seed, 71), true};
    const TrainedBank trained = train_transition_bank(target_data, trainer, [&](const std::string& stage, double done) {
      report("models: " + stage, static_cast<long>(1000 * done), 1000);
    });
    write_json(out / "models.report.json", trained.report);
    save_bank(models_file.string(), trained.bank, trained.report);
  }
  const LoadedBank models = load_bank(models_file.string());

  // 4. The searches.
  report("search", 0, 3);
  const std::uint64_t search_seed = derive_seed(config.seed, 72);
  std::map<std::string, nlohmann::json> searches;
  searches["game"] = search_stage(out, "game", GameSearch(config.game), models.bank, source_data, config.search_trials, config.search_fes, search_seed);
  searches["rmhc"] = search_stage(out, "rmhc", RmhcSearch(), models.bank, source_data, config.search_trials, config.search_fes, search_seed);
  searches["master"] = search_stage(out, "master", MasterSearch(), models.bank, source_data, 1, config.search_fes, search_seed);
  MappedFitness fitness(models.bank, source_data);
  const IntertaskMapping hand = hand_coded_mountain_car_mapping(source_data.task, models.bank.task());

  // 5. Transfer trials.
  std::vector<TransferAgent> agents{{"no-transfer", std::nullopt, {}, 0}, {"hand-coded", hand, {}, fitness.fitness(hand)}};
  for (const char* algorithm : {"game", "rmhc", "master"}) {
    const auto [mapping, f] = best_of(searches[algorithm]);
    auto same = std::find_if(agents.begin() + 2, agents.end(), [&](const TransferAgent& a) { return *a.mapping == mapping; });
    if (same == agents.end()) agents.push_back({algorithm, mapping, {algorithm}, f});
    else {
      same->found_by.push_back(algorithm);
      same->name += std::string("+") + algorithm;
    }
  }
  LoadedAgent source_agent = load_agent(agent_file.string());
  const std::shared_ptr<const SarsaLambda> frozen_source(std::move(source_agent.agent));
  const auto target_defaults = learning_defaults(models.bank.task());
  const TargetLearningSpec learning{target_defaults.tile_coding, target_defaults.sarsa, config.threshold_steps, config.threshold_window,
                                    config.curve_episodes, config.max_episodes};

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
  auto trial_seed = [&](int trial) { return config.seed + static_cast<std::uint64_t>(trial); };
  std::atomic<std::size_t> next{0};
  std::atomic<long> finished{0};
  std::mutex report_mutex;
  std::exception_ptr failure;
  auto worker = [&] {
    auto env = make_environment("mc3d");
    while (true) {
      const std::size_t index = next++;
      if (index >= jobs.size()) return;
      const Job& job = jobs[index];
      const TransferAgent& agent = agents[job.agent];
      const std::uint64_t seed = trial_seed(job.trial);
      try {
        if (!trial_done(trial_file(job), agent, job.trial, seed)) {
          QPrior prior;
          if (agent.mapping)
            prior = QValueReuse::as_prior(std::make_shared<const QValueReuse>(frozen_source, source_data.task, models.bank.task(), *agent.mapping));
          write_json(trial_file(job), trial_json(agent, job.trial, seed, learn_target(*env, learning, prior, seed)));
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(report_mutex);
        if (!failure) failure = std::current_exception();
        next = jobs.size();
        return;
      }
      const long done = ++finished;
      std::lock_guard<std::mutex> lock(report_mutex);
      report("transfer: " + agent.name, done, static_cast<long>(jobs.size()));
    }
  };
  std::vector<std::thread> threads;
  for (int i = 0; i < std::max(1, options.threads); ++i) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);

  // 6. Summary: Table I, time to threshold, rank-sum tests, hypotheses.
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

  // Time to threshold in environment steps (the steps of every episode until the moving
  // average first reaches the threshold): episodes alone saturate at the window size once
  // transfer makes the first episodes short. A trial that never reaches it counts with all of
  // its steps (a lower bound) and is reported apart.
  std::map<std::string, std::vector<double>> times;
  nlohmann::json transfer = nlohmann::json::array();
  for (std::size_t a = 0; a < agents.size(); ++a) {
    std::vector<double> episodes;
    int never = 0;
    for (int t = 0; t < config.transfer_trials; ++t) {
      const nlohmann::json j = read_json(trial_file({a, t}));
      times[agents[a].name].push_back(j["steps_to_threshold"].get<double>());
      if (j["episodes_to_threshold"].is_null()) ++never;
      else episodes.push_back(j["episodes_to_threshold"].get<double>());
    }
    const SampleSummary s = summarize(times[agents[a].name]);
    const SampleSummary e = summarize(episodes);
    transfer.push_back({{"agent", agents[a].name},
                        {"mapping", agents[a].mapping ? nlohmann::json(describe(*agents[a].mapping, source_data.task, models.bank.task())) : nlohmann::json(nullptr)},
                        {"genes", agents[a].mapping ? nlohmann::json(agents[a].mapping->id()) : nlohmann::json(nullptr)},
                        {"offline_fitness", agents[a].mapping ? nlohmann::json(agents[a].fitness) : nlohmann::json(nullptr)},
                        {"found_by", agents[a].found_by},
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
  auto test = [&](const std::string& hypothesis, const std::string& a, const std::string& b) {
    const RankSumResult r = rank_sum_test(times[a], times[b]);
    const double median_a = summarize(times[a]).median, median_b = summarize(times[b]).median;
    tests.push_back({{"hypothesis", hypothesis}, {"a", a}, {"b", b}, {"u", r.u}, {"p", r.p}, {"method", r.method},
                     {"median_a", median_a}, {"median_b", median_b}, {"a_faster_significantly", r.p < 0.05 && median_a < median_b}});
    return tests.back();
  };
  bool h3 = true, h4 = true;
  for (std::size_t a = 1; a < agents.size(); ++a) h3 &= test("H3", agents[a].name, "no-transfer")["a_faster_significantly"].get<bool>();
  for (std::size_t a = 2; a < agents.size(); ++a) {
    const auto row = test("H4", agents[a].name, "hand-coded");
    h4 &= !(row["p"].get<double>() < 0.05 && row["median_a"].get<double>() > row["median_b"].get<double>());
  }
  // H5: does the offline fitness order the mappings as their transfer benefit does?
  std::vector<double> fitness_values, mean_times;
  for (std::size_t a = 1; a < agents.size(); ++a) {
    fitness_values.push_back(agents[a].fitness);
    mean_times.push_back(-summarize(times[agents[a].name]).mean);
  }
  const double rho = spearman(fitness_values, mean_times);
  const double game_best = table[0]["best_fitness"], master_best = table[2]["best_fitness"];
  const double hand_fitness = agents[1].fitness;
  const bool h1 = game_best >= master_best - 1e-12 && game_best >= hand_fitness;
  const bool h2 = table[0]["mean_fes_to_best"].get<double>() < table[2]["mean_fes_to_best"].get<double>() &&
                  table[1]["mean_fes_to_best"].get<double>() < table[2]["mean_fes_to_best"].get<double>();
  const nlohmann::json hypotheses = {
      {{"id", "H1"}, {"claim", "GAME finds a mapping at least as fit (offline) as MASTER's and the hand-coded one"}, {"supported", h1},
       {"evidence", fmt::format("best fitness: GAME {:.6f}, MASTER {:.6f}, hand-coded {:.6f}", game_best, master_best, hand_fitness)}},
      {{"id", "H2"}, {"claim", "GAME and GAME-RMHC find their best mapping with fewer FEs than MASTER"}, {"supported", h2},
       {"evidence", fmt::format("mean FEs to best: GAME {:.1f}, RMHC {:.1f}, MASTER {:.1f}", table[0]["mean_fes_to_best"].get<double>(),
                                table[1]["mean_fes_to_best"].get<double>(), table[2]["mean_fes_to_best"].get<double>())}},
      {{"id", "H3"}, {"claim", "every transfer agent reaches the threshold sooner than no transfer (rank-sum p < 0.05)"}, {"supported", h3},
       {"evidence", "see the H3 rows of the tests"}},
      {{"id", "H4"}, {"claim", "the found mappings transfer at least as well as the hand-coded one (not significantly slower)"},
       {"supported", h4}, {"evidence", "see the H4 rows of the tests"}},
      {{"id", "H5"}, {"claim", "a higher offline fitness means faster transfer (Spearman rho > 0 between fitness and -time)"},
       {"supported", rho > 0}, {"evidence", fmt::format("Spearman rho = {:.3f} over {} mappings", rho, fitness_values.size())}}};

  const nlohmann::json summary = {{"experiment", kExperimentName},
                                  {"config", config.to_json()},
                                  {"hand_coded_fitness", hand_fitness},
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
