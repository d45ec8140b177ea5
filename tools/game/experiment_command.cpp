// `game experiment mountain-car`: the whole chain, resumable.

#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "experiments/runner/mountain_car_experiment.h"
#include "game/cli.h"
#include "game/progress.h"
#include "util/atomic_file.h"
#include "util/errors.h"

namespace game::cli {

namespace {

struct ExperimentCliOptions {
  std::string config;
  int trials = 0;
  std::string out = "results/mc";
  bool resume = false;
  bool force = false;
};

void run_experiment(const ExperimentCliOptions& o, const GlobalOptions& global) {
  nlohmann::json j = nlohmann::json::object();
  if (!o.config.empty()) {
    try {
      j = nlohmann::json::parse(read_file(o.config));
    } catch (const nlohmann::json::parse_error& e) {
      throw InputError(fmt::format("{}: not valid JSON ({})", o.config, e.what()));
    }
  }
  MountainCarExperimentConfig config = MountainCarExperimentConfig::from_json(j, o.config.empty() ? "defaults" : o.config);
  if (o.trials < 0) throw InputError(fmt::format("--trials must be >= 1, got {}", o.trials));
  if (o.trials > 0) config.transfer_trials = o.trials;
  if (global.seed_given) config.seed = global.seed;
  ExperimentOptions options;
  options.out = o.out;
  options.resume = o.resume;
  options.force = o.force;
  options.threads = configure_threads(global.threads);
  options.report_script = std::string(GAME_SOURCE_DIR) + "/experiments/mountain_car_report.py";
  Progress progress("experiment mountain-car");
  bool transfer_started = false;
  double transfer_start = 0;
  const nlohmann::json summary = run_mountain_car_experiment(config, options, [&](const std::string& stage, long done, long total) {
    progress.update([&] {
      const double elapsed = progress.elapsed_seconds();
      if (stage.rfind("transfer", 0) == 0 && done > 0) {
        if (!transfer_started) {
          transfer_started = true;
          transfer_start = elapsed;
        }
        const double rate = (elapsed - transfer_start) / static_cast<double>(done);
        return fmt::format("{}  trial {}/{}  {:.0f}s elapsed, about {:.0f}s left", stage, done, total, elapsed, rate * static_cast<double>(total - done));
      }
      if (stage.rfind("tuning", 0) == 0 && done > 0)
        return fmt::format("{}  run {}/{}  {:.0f}s elapsed", stage, done, total, elapsed);
      if (stage.rfind("models", 0) == 0 && done > 0)
        return fmt::format("{}  {:.0f}%  {:.0f}s elapsed", stage, done / 10.0, elapsed);
      return fmt::format("{}  {:.0f}s elapsed", stage, elapsed);
    });
  });
  progress.finish(fmt::format("done in {:.0f}s: {}/report.md", progress.elapsed_seconds(), o.out));
  std::cout << nlohmann::json{{"out", o.out}, {"report", o.out + "/report.md"}, {"hypotheses", summary["hypotheses"]}}.dump(2) << std::endl;
}

}  // namespace

void register_experiment_commands(CLI::App& app, const GlobalOptions& global, CommandTable& table) {
  auto* experiment = app.add_subcommand("experiment", "Run a whole experiment of the paper, end to end");
  experiment->require_subcommand(1);
  auto o = std::make_shared<ExperimentCliOptions>();
  auto* mc = experiment->add_subcommand("mountain-car",
                                        "MC2D -> MC3D: datasets, models, GAME / GAME-RMHC / MASTER, transfer trials, statistics, report");
  mc->add_option("--config", o->config, "Config JSON (see experiments/mountain_car.json; unknown keys are refused)");
  mc->add_option("--trials", o->trials, "Transfer trials per agent (overrides the config's transfer_trials)");
  mc->add_option("--out", o->out, "Output folder")->capture_default_str();
  mc->add_flag("--resume", o->resume, "Go on with a run that stopped: finished stages and trials are kept");
  mc->add_flag("--force", o->force, "Replace what the output folder holds");
  table.add(mc, [o, &global] { run_experiment(*o, global); });
}

}  // namespace game::cli
