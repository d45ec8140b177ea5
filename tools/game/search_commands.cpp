// `game fitness` and `game evolve`: the offline evaluation of mappings, and the searches.

#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "data/dataset_file.h"
#include "distributed/cluster.h"
#include "envs/registry.h"
#include "fitness/mapped_fitness.h"
#include "fitness/mapping_problem.h"
#include "fitness/search_trials.h"
#include "game/cli.h"
#include "game/file_options.h"
#include "game/progress.h"
#include "objectives/objective_factory.h"
#include "rl/agent_file.h"
#include "search/game_search.h"
#include "search/island_game.h"
#include "search/searcher_factory.h"
#include "transfer/transfer_method.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/json_text.h"
#include "util/random.h"
#include "util/seed_streams.h"

namespace game::cli {

namespace {

using Problem = MappingProblem;

struct FitnessOptions {
  std::string models, source, mapping;
};

void run_fitness(const FitnessOptions& o) {
  Problem p = load_mapping_problem(o.models, o.source);
  const TaskSpec& target = p.models.bank.task();
  const IntertaskMapping mapping = parse_mapping(o.mapping, p.source.task, target);
  MappedFitness fitness(p.models.bank, p.source);
  std::cout << nlohmann::json{{"fitness", fitness.fitness(mapping)},
                              {"mapping", mapping_names_json(mapping, p.source.task, target)},
                              {"genes", mapping.id()},
                              {"pairs", pairs_json(fitness, mapping)}}
                   .dump(2)
            << std::endl;
}

struct EvolveOptions {
  std::string algorithm = "game";
  std::string models, source, out;
  long fes = 240;
  int trials = 10;
  GameSettings game;
  std::string crossover = "fusion";
  double master_limit = 1e7;
  bool force = false;
  std::string settings;  // JSON object over the flags' settings
  std::string objective = "fitness";
  std::string target, agent, method;  // the transferred-value and model-rollout objectives'
  std::optional<double> weight_scale;  // the CMAC methods' factor
  std::string transfer_settings;       // JSON object: the method's settings (transfer/transfer_method.h)
  ObjectiveSettings objective_settings;
  IslandSettings islands{0, 5};  // islands 0: one population per trial
};

// The objective's factory for the trials; `target` and `agent` stay alive as long as it is used.
FitnessFactory objective_factory(const EvolveOptions& o, const Problem& p, std::unique_ptr<TransitionDataset>& target,
                                 std::shared_ptr<const TransferredValues>& transfer) {
  const bool needs_target = objective_needs_transfer(o.objective);
  if (needs_target && (o.target.empty() || o.agent.empty()))
    throw InputError(fmt::format("--objective {} needs --target (D_target) and --agent (the source agent)", o.objective));
  if (!o.target.empty()) target = std::make_unique<TransitionDataset>(load_dataset(o.target));
  if (!o.agent.empty()) {
    auto source = std::make_shared<const LoadedAgent>(load_agent(o.agent));
    const std::string method = !o.method.empty() ? o.method : task_family(p.source.task.name).default_transfer_method();
    nlohmann::json settings = nlohmann::json::object();
    if (!o.transfer_settings.empty()) settings = parse_json(o.transfer_settings, "--transfer-settings");
    if (!settings.is_object()) throw InputError(fmt::format("--transfer-settings must be a JSON object, got '{}'", o.transfer_settings));
    if (o.weight_scale) settings["weight_scale"] = *o.weight_scale;
    transfer = std::make_shared<const TransferredValues>(source, p.models.bank.task(), method, settings);
  }
  const ObjectiveInputs inputs{p.models.bank, p.source, target.get(), transfer};
  make_objective(o.objective, inputs, o.objective_settings);  // refuses a bad name or input now, not in a trial
  return [&o, inputs] { return make_objective(o.objective, inputs, o.objective_settings); };
}

std::unique_ptr<Searcher> searcher_from(const EvolveOptions& o) {
  nlohmann::json settings = nlohmann::json::object();
  if (o.algorithm == "game" || o.algorithm == "exact-actions")  // exact-actions' state search is GAME's by default
    settings = {{"population", o.game.population}, {"crossover_rate", o.game.crossover_rate}, {"mutation_rate", o.game.mutation_rate},
                {"crossover", o.crossover},        {"tournament", o.game.tournament},         {"elite", o.game.elite}};
  if (o.algorithm == "master") settings = {{"limit", o.master_limit}, {"force", o.force}};
  if (!o.settings.empty()) {
    nlohmann::json extra;
    try {
      extra = parse_json(o.settings, "--settings");
    } catch (const InputError&) {
      throw InputError(fmt::format("--settings must be a JSON object, got '{}'", o.settings));
    }
    if (!extra.is_object()) throw InputError(fmt::format("--settings must be a JSON object, got '{}'", o.settings));
    settings.update(extra);
  }
  return make_searcher(o.algorithm, settings);
}

// `evolve --islands N`: each trial one island-model GAME (search/island_game.h), its islands
// over the MPI job's ranks when there are several; the root prints and writes.
void run_island_evolve(const EvolveOptions& o, const GlobalOptions& global) {
  if (o.algorithm != "game") throw InputError(fmt::format("--islands runs GAME only, got --algo {}", o.algorithm));
  const nlohmann::json settings = searcher_from(o)->settings_json();
  const GameSettings game = GameSettings::from_json(settings, "--settings", GameSettings{});
  Problem p = load_mapping_problem(o.models, o.source);
  const TaskSpec& target = p.models.bank.task();
  configure_threads(global.threads);
  Cluster& ranks = world();
  Progress progress(fmt::format("evolve game, {} islands", o.islands.islands));
  nlohmann::json trials = nlohmann::json::array();
  for (int t = 0; t < o.trials; ++t) {
    const std::uint64_t seed = derive_seed(global.seed, seed_streams::kSearchTrial, static_cast<std::uint64_t>(t));
    nlohmann::json trial = run_island_game(
        game, o.islands, [&] { return std::make_unique<MappedFitness>(p.models.bank, p.source); }, o.fes, seed, ranks);
    if (!ranks.is_root()) continue;
    const IntertaskMapping best{trial["state"].get<std::vector<int>>(), trial["action"].get<std::vector<int>>()};
    trial["seed"] = seed;
    trial["names"] = mapping_names_json(best, p.source.task, target);
    trial["description"] = describe(best, p.source.task, target);
    long accepted = 0;
    for (const auto& m : trial["migrations"]) accepted += m["accepted"].get<bool>() ? 1 : 0;
    fmt::print("trial {:>3}  seed {:>20}  fitness {:.8f}  FEs {:>6}  best on island {}  migrations {} ({} accepted)  {}\n", t + 1, seed,
               trial["fitness"].get<double>(), trial["fes"].get<long>(), trial["best_island"].get<int>(), trial["migrations"].size(), accepted,
               trial["description"].get<std::string>());
    std::fflush(stdout);
    progress.update([&] { return fmt::format("trial {}/{}  {:.1f}s", t + 1, o.trials, progress.elapsed_seconds()); });
    trials.push_back(std::move(trial));
  }
  if (!ranks.is_root()) return;
  progress.finish(fmt::format("{} trials, {:.2f}s", o.trials, progress.elapsed_seconds()));
  const nlohmann::json result = {{"algorithm", "game-islands"},
                                 {"settings", settings},
                                 {"islands", o.islands.to_json()},
                                 {"fes", o.fes},
                                 {"source_task", p.source.task.name},
                                 {"target_task", target.name},
                                 {"seed", global.seed},
                                 {"ranks", ranks.size()},
                                 {"models", o.models},
                                 {"source", o.source},
                                 {"trials", trials}};
  if (!o.out.empty()) write_file_atomically(o.out, result.dump(2) + "\n");
}

void run_evolve(const EvolveOptions& o, const GlobalOptions& global) {
  if (o.trials < 1) throw InputError(fmt::format("--trials must be >= 1, got {}", o.trials));
  if (o.fes < 1) throw InputError(fmt::format("--fes must be >= 1, got {}", o.fes));
  // (CLI11's own range check printed its bound, 1.8e308, in 300 digits.)
  if (o.islands.islands < 0) throw InputError(fmt::format("--islands must be >= 0 (0: one population per trial), got {}", o.islands.islands));
  check_file_options({{"--models", o.models}, {"--source", o.source}, {"--target", o.target}, {"--agent", o.agent}}, {{"--out", o.out}});
  refuse_oversized_search(o.trials, o.fes, "evolve", "lower --fes or --trials");
  if (o.islands.islands > 0) return run_island_evolve(o, global);
  const auto searcher = searcher_from(o);
  Problem p = load_mapping_problem(o.models, o.source);
  Progress progress("evolve " + searcher->name());
  const bool root = world().is_root();  // under MPI the trials spread over the ranks; the root prints and writes
  int finished = 0;
  std::unique_ptr<TransitionDataset> target_data;
  std::shared_ptr<const TransferredValues> transfer;
  const FitnessFactory make_fitness = objective_factory(o, p, target_data, transfer);  // refuses a bad objective before any output
  if (root)
    fmt::print("{:>5} {:>20} {:>12} {:>6} {:>11} {:>11} {:>11} {:>12} {:>12} {:>8}  mapping\n", "trial", "seed", "fitness", "FEs", "FEs to best",
               "comparisons", "cmp to best", "net tuples", "to best", "seconds");
  nlohmann::json result = run_search_trials(
      *searcher, make_fitness, p.source.task, p.models.bank.task(), o.trials, o.fes, global.seed,
      [&](int t, const nlohmann::json& r) {
        fmt::print("{:>5} {:>20} {:>12.8f} {:>6} {:>11} {:>11} {:>11} {:>12} {:>12} {:>8.3f}  {}\n", t + 1, r["seed"].get<std::uint64_t>(),
                   r["fitness"].get<double>(), r["fes"].get<long>(), r["fes_to_best"].get<long>(), r["comparisons"].get<long>(),
                   r["comparisons_to_best"].get<long>(), r["network_tuples"].get<long>(), r["network_tuples_to_best"].get<long>(),
                   r["seconds"].get<double>(), r["description"].get<std::string>());
        std::fflush(stdout);
        ++finished;
        progress.update([&] { return fmt::format("trial {}/{}  {:.1f}s", finished, o.trials, progress.elapsed_seconds()); });
      },
      configure_threads(global.threads));
  if (!root) return;
  progress.finish(fmt::format("{} trials, {:.2f}s", o.trials, progress.elapsed_seconds()));
  result["objective"] = o.objective;
  result["models"] = o.models;
  result["source"] = o.source;
  if (!o.out.empty()) write_file_atomically(o.out, result.dump(2) + "\n");
}

}  // namespace

void register_search_commands(CLI::App& app, const GlobalOptions& global, CommandTable& table) {
  auto f = std::make_shared<FitnessOptions>();
  auto* fitness = app.add_subcommand("fitness", "Offline fitness of one mapping: JSON with the per-(action, variable) breakdown");
  fitness->add_option("--models", f->models, "Target task's models bundle (game models train)")->required();
  fitness->add_option("--source", f->source, "Source task's dataset (game data collect)")->required();
  fitness
      ->add_option("--mapping", f->mapping,
                   "\"s0,s1,...|a0,a1,...\": source variable per target variable, source action per target action (indices or names)")
      ->required();
  table.add(fitness, [f] { run_fitness(*f); });

  auto e = std::make_shared<EvolveOptions>();
  auto* evolve =
      app.add_subcommand("evolve", "Search mappings with GAME, GAME-RMHC, MASTER, exact action genes or MAP-Elites; prints a table, writes JSON");
  evolve
      ->add_option("--algo", e->algorithm,
                   "game | rmhc | master | exact-actions (state genes searched, action genes solved exactly per state mapping) | "
                   "map-elites (an archive over distinct source actions x distinct source variables)")
      ->capture_default_str();
  evolve->add_option("--models", e->models, "Target task's models bundle")->required();
  evolve->add_option("--source", e->source, "Source task's dataset")->required();
  evolve
      ->add_option("--fes", e->fes,
                   "Fitness-evaluation budget per trial (MASTER always does its full count; exact-actions counts one FE per state mapping "
                   "solved, whose u x v action scores show in the network-tuple count)")
      ->capture_default_str();
  evolve->add_option("--trials", e->trials, "Independent trials (seeds derived from --seed)")->capture_default_str();
  evolve->add_option("--pop", e->game.population, "GAME population size")->capture_default_str();
  evolve->add_option("--pc", e->game.crossover_rate, "GAME crossover probability")->capture_default_str();
  evolve->add_option("--pm", e->game.mutation_rate, "GAME per-gene mutation rate")->capture_default_str();
  evolve->add_option("--crossover", e->crossover, "GAME crossover: one-point | fusion")->capture_default_str();
  evolve->add_option("--tournament", e->game.tournament, "GAME tournament size")->capture_default_str();
  evolve->add_option("--elite", e->game.elite, "GAME elites kept per generation")->capture_default_str();
  evolve->add_option("--master-limit", e->master_limit, "MASTER refuses beyond this many FEs")->capture_default_str();
  evolve->add_flag("--force", e->force, "MASTER: go on beyond the limit");
  evolve->add_option("--settings", e->settings,
                     "Searcher settings as a JSON object, over the flags above: exact-actions {\"search\": \"game\" | \"rmhc\", and GAME's "
                     "population, crossover_rate, mutation_rate, crossover, tournament, elite, which the GAME flags also set}; map-elites "
                     "{initial, batch, tournament, crossover_rate, mutation_rate, crossover, novel}; game and master take their keys too, and "
                     "game and rmhc {\"exact_actions\": true} run exact-actions with that state search");
  evolve->add_option(
      "--out", e->out,
      "Result JSON: {algorithm, settings, trials: [{seed, state, action, names, fitness, fes, comparisons, fes_to_best, network_tuples, "
      "network_tuples_to_best, seconds, trace, archive (map-elites)}]}");
  evolve
      ->add_option("--objective", e->objective, "What the search maximises: fitness (the paper's), discriminative, transferred-value, model-rollout")
      ->capture_default_str();
  evolve->add_option("--target", e->target, "Target task's dataset D_target (transferred-value, model-rollout)");
  evolve->add_option("--agent", e->agent, "Source agent file (transferred-value, model-rollout)");
  evolve->add_option("--method", e->method,
                     fmt::format("Transfer method of the values: {} (default: the source task's)", fmt::join(transfer_method_names(), " | ")));
  evolve->add_option("--transfer-settings", e->transfer_settings,
                     "The method's settings as a JSON object, e.g. '{\"cmac_transfer\": \"copy\"}' (transfer/transfer_method.h)");
  evolve->add_option("--weight-scale", e->weight_scale, "The CMAC methods' factor on the transferred weights (default 1)");
  // Checked as text before the conversion, which would wrap -5 into a huge std::size_t.
  evolve->add_option("--value-tuples", e->objective_settings.value_tuples, "transferred-value: D_target rows used")
      ->capture_default_str()
      ->check(CLI::Range(1L, kMaxValueTuples));
  evolve->add_option("--rollout-starts", e->objective_settings.rollout_starts, "model-rollout: start states")
      ->capture_default_str()
      ->check(CLI::Range(1L, kMaxRolloutStarts));
  evolve->add_option("--rollout-horizon", e->objective_settings.rollout_horizon, "model-rollout: steps per rollout")->capture_default_str();
  evolve
      ->add_option("--islands", e->islands.islands,
                   "GAME as an island model: this many populations of --pop in a ring, --fes counted over all of them (under mpirun, "
                   "island i runs on rank i mod K; the result does not depend on K); JSON: every island's trace and the migrations");
  evolve->add_option("--migration-interval", e->islands.interval, "Island model: generations between migrations of each island's best")
      ->capture_default_str();
  table.add(evolve, [e, &global] { run_evolve(*e, global); });
}

}  // namespace game::cli
