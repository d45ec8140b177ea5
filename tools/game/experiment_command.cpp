// `game experiment mountain-car | keepaway`: a domain's whole chain, resumable.

#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "distributed/cluster.h"
#include "experiments/runner/keepaway_domain.h"
#include "experiments/runner/mountain_car_domain.h"
#include "experiments/runner/pipeline.h"
#include "game/cli.h"
#include "game/progress.h"
#include "util/atomic_file.h"
#include "util/errors.h"

namespace game::cli {

namespace {

struct ExperimentCliOptions {
  std::string config;
  int trials = 0;
  std::string out;
  bool resume = false;
  bool force = false;
};

nlohmann::json read_config(const std::string& path) {
  if (path.empty()) return nlohmann::json::object();
  try {
    return nlohmann::json::parse(read_file(path));
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(fmt::format("{}: not valid JSON ({})", path, e.what()));
  }
}

// The domain of `name`, its config read from o.config and overridden by --trials and --seed.
std::unique_ptr<TransferDomain> make_domain(const std::string& name, const ExperimentCliOptions& o, const GlobalOptions& global) {
  if (o.trials < 0) throw InputError(fmt::format("--trials must be >= 1, got {}", o.trials));
  const nlohmann::json j = read_config(o.config);
  const std::string origin = o.config.empty() ? "defaults" : o.config;
  auto configured = [&](auto config) {
    if (o.trials > 0) config.transfer_trials = o.trials;
    if (global.seed_given) config.seed = global.seed;
    return config;
  };
  if (name == "mountain-car") return std::make_unique<MountainCarDomain>(configured(MountainCarExperimentConfig::from_json(j, origin)));
  return std::make_unique<KeepawayDomain>(configured(KeepawayExperimentConfig::from_json(j, origin)));
}

std::string progress_line(const std::string& stage, long done, long total, double elapsed, double& transfer_start) {
  if (stage.rfind("transfer", 0) == 0 && done > 0) {
    if (transfer_start < 0) transfer_start = elapsed;
    const double rate = (elapsed - transfer_start) / static_cast<double>(done);
    return fmt::format("{}  trial {}/{}  {:.0f}s elapsed, about {:.0f}s left", stage, done, total, elapsed, rate * static_cast<double>(total - done));
  }
  if (stage.rfind("search", 0) == 0 && total > 0) return fmt::format("{}  trial {}/{}  {:.0f}s elapsed", stage, done, total, elapsed);
  if (stage.rfind("tuning", 0) == 0 && done > 0) return fmt::format("{}  run {}/{}  {:.0f}s elapsed", stage, done, total, elapsed);
  if (stage.rfind("models", 0) == 0 && done > 0) return fmt::format("{}  {:.0f}%  {:.0f}s elapsed", stage, done / 10.0, elapsed);
  return fmt::format("{}  {:.0f}s elapsed", stage, elapsed);
}

void run_domain(const std::string& name, const std::string& report_script, const ExperimentCliOptions& o, const GlobalOptions& global) {
  const auto domain = make_domain(name, o, global);
  ExperimentOptions options;
  options.out = o.out;
  options.resume = o.resume;
  options.force = o.force;
  options.threads = configure_threads(global.threads);
  options.report_script = std::string(GAME_SOURCE_DIR) + "/experiments/" + report_script;
  Progress progress("experiment " + name);
  double transfer_start = -1;
  const nlohmann::json summary = run_experiment(*domain, options, [&](const std::string& stage, long done, long total) {
    progress.update([&] { return progress_line(stage, done, total, progress.elapsed_seconds(), transfer_start); });
  });
  if (!world().is_root()) return;  // an MPI job's other ranks: the root wrote the run folder
  progress.finish(fmt::format("done in {:.0f}s: {}/report.md", progress.elapsed_seconds(), o.out));
  std::cout << nlohmann::json{{"out", o.out}, {"report", o.out + "/report.md"}, {"hypotheses", summary["hypotheses"]}}.dump(2) << std::endl;
}

void add_domain(CLI::App* experiment, const char* name, const char* about, const char* config, const char* out, const char* report_script,
                const GlobalOptions& global, CommandTable& table) {
  auto o = std::make_shared<ExperimentCliOptions>();
  o->out = out;
  auto* command = experiment->add_subcommand(name, about);
  command->add_option("--config", o->config, fmt::format("Config JSON (see {}; unknown keys are refused)", config));
  command->add_option("--trials", o->trials, "Transfer trials per agent (overrides the config's transfer_trials)");
  command->add_option("--out", o->out, "Output folder")->capture_default_str();
  command->add_flag("--resume", o->resume, "Go on with a run that stopped: finished stages and trials are kept");
  command->add_flag("--force", o->force, "Replace what the output folder holds");
  const std::string domain = name, script = report_script;
  table.add(command, [o, &global, domain, script] { run_domain(domain, script, *o, global); });
}

}  // namespace

void register_experiment_commands(CLI::App& app, const GlobalOptions& global, CommandTable& table) {
  auto* experiment = app.add_subcommand("experiment", "Run a whole experiment of the paper, end to end");
  experiment->require_subcommand(1);
  add_domain(experiment, "mountain-car", "MC2D -> MC3D: datasets, models, GAME / GAME-RMHC / MASTER, transfer trials, statistics, report",
             "experiments/mountain_car.json", "results/mc", "mountain_car_report.py", global, table);
  add_domain(experiment, "keepaway", "3v2 -> 4v3 Keepaway: datasets, 76 networks, GAME / GAME-RMHC, CMAC transfer trials, Table II, Figures 2 and 4",
             "experiments/keepaway.json", "results/keepaway", "keepaway_experiment_report.py", global, table);
}

}  // namespace game::cli
