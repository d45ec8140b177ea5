// `game experiment DOMAIN` for every registered domain (domain_registry.h): its whole chain,
// resumable; `game experiment h5 --domain DOMAIN`: the H5 study over one.

#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "distributed/cluster.h"
#include "experiments/runner/domain_registry.h"
#include "experiments/runner/h5_study.h"
#include "experiments/runner/pipeline.h"
#include "experiments/runner/report_script.h"
#include "game/cli.h"
#include "game/progress.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/json_text.h"
#include "util/file_identity.h"
#include "util/interrupt_cleanup.h"

namespace game::cli {

namespace {

struct ExperimentCliOptions {
  std::string config;
  std::optional<int> trials;  // --trials: replaces the config's trial count (absent: the config's)
  std::string out;
  bool resume = false;
  bool force = false;
};

nlohmann::json read_config(const std::string& path) {
  if (path.empty()) return nlohmann::json::object();
  return read_json_file(path);
}

// --trials put into the config `j` as `key`, so the config's reader checks it in the key's own
// range (--trials 0 is refused there, not taken as "the config's"); `origin` then says so.
void put_trials(nlohmann::json& j, const char* key, const std::optional<int>& trials, std::string& origin) {
  if (!trials || !j.is_object()) return;  // not an object: the config's reader refuses it
  j[key] = *trials;
  origin += " with --trials";
}

// The domain of `name` on config `j` (from `origin`), overridden by --seed.
std::unique_ptr<TransferDomain> domain_of(const std::string& name, const nlohmann::json& j, const std::string& origin, const GlobalOptions& global) {
  return find_domain(name).make(j, origin, global.seed_given ? std::optional<std::uint64_t>(global.seed) : std::nullopt);
}

// The domain of `name`, its config read from o.config and overridden by --trials and --seed.
std::unique_ptr<TransferDomain> make_domain(const std::string& name, const ExperimentCliOptions& o, const GlobalOptions& global) {
  nlohmann::json j = read_config(o.config);
  std::string origin = o.config.empty() ? "defaults" : o.config;
  put_trials(j, "transfer_trials", o.trials, origin);
  return domain_of(name, j, origin, global);
}

struct H5CliOptions {
  ExperimentCliOptions run;
  std::string domain;
  std::string from;
  std::optional<int> rerank, rerank_episodes;  // absent: the config's
};

// The study: its config from --config, the domain's from --from's experiment.json (when given)
// patched by the config's "domain" keys, --trials overriding the study's trials.
std::unique_ptr<H5Study> make_study(const H5CliOptions& o, const GlobalOptions& global) {
  nlohmann::json j = read_config(o.run.config);
  const std::string config_origin = o.run.config.empty() ? "defaults" : o.run.config;
  std::string origin = config_origin;
  put_trials(j, "trials", o.run.trials, origin);
  H5Config config = H5Config::from_json(j, origin, o.domain);
  if (o.rerank) {
    if (*o.rerank < 0) throw InputError(fmt::format("--rerank must be >= 0, got {}", *o.rerank));
    config.rerank_k = *o.rerank;
  }
  if (o.rerank_episodes) {
    if (*o.rerank_episodes < 1) throw InputError(fmt::format("--rerank-episodes must be >= 1, got {}", *o.rerank_episodes));
    config.rerank_episodes = *o.rerank_episodes;
  }
  nlohmann::json domain_config = nlohmann::json::object();
  std::string domain_origin = config_origin + ": domain";
  refuse_clashing_files({{"--from", o.from}}, {{"--out", o.run.out}});  // --force would empty the run it reads
  if (!o.from.empty()) {
    const std::string marker = o.from + "/experiment.json";
    nlohmann::json run;
    try {
      run = read_json_file(marker);
    } catch (const std::exception& e) {
      throw InputError(fmt::format("{}: --from needs a run folder of game experiment {} ({})", marker, o.domain, e.what()));
    }
    if (run.value("experiment", "") != o.domain)
      throw InputError(fmt::format("{}: 'experiment' is {}, not {}", marker, brief_json(run.value("experiment", nlohmann::json(nullptr))), o.domain));
    domain_config = run.at("config");
    domain_origin = marker + " patched by " + domain_origin;
  }
  const nlohmann::json reused = domain_config;
  domain_config.merge_patch(config.domain);
  auto domain = domain_of(o.domain, domain_config, domain_origin, global);
  // The study reuses the run's datasets, models and searches: their keys must stay the run's.
  const nlohmann::json studied = domain->config_json();
  const std::vector<std::string> free = domain->trial_only_keys();
  if (!o.from.empty())
    for (const auto& [key, value] : studied.items()) {
      if (std::find(free.begin(), free.end(), key) != free.end() || (reused.contains(key) && reused.at(key) == value)) continue;
      throw InputError(fmt::format("{}: domain.{} would be {} where the run in --from {} has {}: the study reuses that run's datasets, models "
                                   "and searches, so only its trial keys may change ({})",
                                   config_origin, key, brief_json(value), o.from, brief_json(reused.value(key, nlohmann::json(nullptr))),
                                   fmt::join(free, ", ")));
    }
  return std::make_unique<H5Study>(std::move(domain), find_domain(o.domain).benefit, std::move(config), o.from);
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

void run_domain(const std::string& name, const std::string& report_script, const ExperimentCliOptions& o, const GlobalOptions& global,
                std::unique_ptr<TransferDomain> domain) {
  ExperimentOptions options;
  options.out = o.out;
  options.resume = o.resume;
  options.force = o.force;
  options.threads = configure_threads(global.threads);
  options.report_script = find_report_script(report_script);  // before any work: a missing script is said now
  say_resumable_on_interrupt();
  Progress progress("experiment " + name);
  double transfer_start = -1;
  const nlohmann::json summary = run_experiment(*domain, options, [&](const std::string& stage, long done, long total) {
    progress.update([&] { return progress_line(stage, done, total, progress.elapsed_seconds(), transfer_start); });
  });
  if (!world().is_root()) return;  // an MPI job's other ranks: the root wrote the run folder
  progress.finish(fmt::format("done in {:.0f}s: {}/report.md", progress.elapsed_seconds(), o.out));
  std::cout << nlohmann::json{{"out", o.out}, {"report", o.out + "/report.md"}, {"hypotheses", summary["hypotheses"]}}.dump(2) << std::endl;
}

void add_domain(CLI::App* experiment, const DomainEntry& entry, const GlobalOptions& global, CommandTable& table) {
  auto o = std::make_shared<ExperimentCliOptions>();
  o->out = entry.default_out;
  auto* command = experiment->add_subcommand(entry.name, entry.about);
  command->add_option("--config", o->config, fmt::format("Config JSON (see {}; unknown keys are refused)", entry.default_config));
  command->add_option("--trials", o->trials, "Transfer trials per agent (overrides the config's transfer_trials)");
  command->add_option("--out", o->out, "Output folder")->capture_default_str();
  command->add_flag("--resume", o->resume, "Go on with a run that stopped: finished stages and trials are kept");
  command->add_flag("--force", o->force, "Replace what the output folder holds");
  const std::string domain = entry.name, script = entry.report_script;
  table.add(command, [o, &global, domain, script] { run_domain(domain, script, *o, global, make_domain(domain, *o, global)); });
}

void add_h5(CLI::App* experiment, const GlobalOptions& global, CommandTable& table) {
  auto o = std::make_shared<H5CliOptions>();
  auto* command = experiment->add_subcommand(
      "h5",
      "The H5 study: many candidate mappings, each transferred in trials and scored offline; Spearman's rho of each score against each benefit");
  command->add_option("--domain", o->domain, fmt::format("{}", fmt::join(domain_names(), " | ")))->required()->check(CLI::IsMember(domain_names()));
  command->add_option("--config", o->run.config, "Study config JSON (see experiments/h5_*.json; unknown keys are refused)");
  command->add_option("--from", o->from,
                      "A finished run folder of the domain's experiment: its datasets, source agent, models and searches are reused");
  command->add_option("--trials", o->run.trials, "Transfer trials per candidate (overrides the config's trials)");
  command->add_option("--out", o->run.out, "Output folder (default results/h5-DOMAIN)");
  command->add_option("--rerank", o->rerank, "Online re-ranking: look at each score's top K in the target (overrides the config's rerank.k)");
  command->add_option("--rerank-episodes", o->rerank_episodes, "Episodes of each look (domains that rerank; overrides rerank.episodes)");
  command->add_flag("--resume", o->run.resume, "Go on with a run that stopped: finished stages and trials are kept");
  command->add_flag("--force", o->run.force, "Replace what the output folder holds");
  table.add(command, [o, &global] {
    if (o->run.out.empty()) o->run.out = "results/h5-" + o->domain;
    run_domain("h5 " + o->domain, "h5_report.py", o->run, global, make_study(*o, global));
  });
}

}  // namespace

void register_experiment_commands(CLI::App& app, const GlobalOptions& global, CommandTable& table) {
  auto* experiment = app.add_subcommand("experiment", "Run a whole experiment of the paper, end to end");
  experiment->require_subcommand(1);
  for (const DomainEntry& entry : registered_domains()) add_domain(experiment, entry, global, table);
  add_h5(experiment, global, table);
}

}  // namespace game::cli
