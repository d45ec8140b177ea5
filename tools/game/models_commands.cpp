// `game models train`, `game models info`, `game models eval`: the transition networks.

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include <torch/torch.h>

#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "data/dataset_file.h"
#include "data/dataset_tensors.h"
#include "distributed/cluster.h"
#include "game/cli.h"
#include "game/file_options.h"
#include "game/training_progress.h"
#include "models/bank_file.h"
#include "models/transition_trainer.h"
#include "rl/task_json.h"
#include "util/atomic_file.h"
#include "util/errors.h"

namespace game::cli {

namespace {

struct TrainOptions {
  std::string data;
  std::string out;
  std::string grid;
  int folds = 5;
  double test_fraction = 0.2;
};

// M.pt -> M.report.json
std::string report_path(const std::string& model_path) {
  const auto dot = model_path.rfind('.');
  const auto slash = model_path.rfind('/');
  const bool has_extension = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  return (has_extension ? model_path.substr(0, dot) : model_path) + ".report.json";
}

void run_train(const TrainOptions& o, const GlobalOptions& global) {
  check_file_options({{"--data", o.data}, {"--grid", o.grid}}, {{"--out", o.out}, {"the report (--out's .report.json)", report_path(o.out)}});
  TrainerOptions options;
  if (!o.grid.empty()) options.grid = load_grid(o.grid);
  options.folds = o.folds;
  options.test_fraction = o.test_fraction;
  options.seed = global.seed;
  const TransitionDataset data = load_dataset(o.data);
  TrainingProgress progress(data.task.name);
  TrainedBank trained;
  try {
    trained = train_transition_bank(data, options, [&](const std::string& stage, double done) { progress.update(stage, done); });
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", o.data, e.what()));
  }
  if (!world().is_root()) return;  // under MPI the root refits and writes
  progress.finish(trained.networks.size());
  trained.report["data"] = o.data;
  // The report first: when the bundle then fails to be written, the report is taken back, so a
  // failed training leaves neither (each file is written atomically on its own).
  write_file_atomically(report_path(o.out), trained.report.dump(2) + "\n");
  try {
    save_bank(o.out, trained.bank, trained.report);
  } catch (...) {
    std::remove(report_path(o.out).c_str());
    throw;
  }

  nlohmann::json summary = {{"models", o.out}, {"report", report_path(o.out)}, {"seconds", trained.report["seconds"]}};
  double worst = 1.0, mean = 0.0;
  for (const auto& n : trained.networks) {
    worst = std::min(worst, 1.0 - n.test_mse);
    mean += (1.0 - n.test_mse) / static_cast<double>(trained.networks.size());
  }
  summary["networks"] = trained.networks.size();
  summary["mean_test_one_minus_mse"] = mean;
  summary["worst_test_one_minus_mse"] = worst;
  std::cout << summary.dump(2) << std::endl;
}

void run_info(const std::string& path) {
  const LoadedBank loaded = load_bank(path);
  const TransitionBank& bank = loaded.bank;
  nlohmann::json groups = nlohmann::json::array();
  for (const auto& g : bank.groups()) groups.push_back({{"architecture", g.networks.architecture().name()}, {"networks", g.networks.count()}});
  nlohmann::json networks = nlohmann::json::array();
  if (loaded.report.contains("networks"))
    for (const auto& n : loaded.report["networks"])
      networks.push_back({{"action", n["action"]}, {"variable", n["variable"]}, {"chosen", n["chosen"]}, {"test_mse", n["test_mse"]}});
  nlohmann::json info = {{"task", task_to_json(bank.task())}, {"groups", groups}, {"networks", networks}};
  for (const char* key : {"grid", "folds", "test_fraction", "seed", "seconds", "dataset"})
    if (loaded.report.contains(key)) info[key] = loaded.report[key];
  std::cout << info.dump(2) << std::endl;
}

struct EvalOptions {
  std::string models;
  std::string data;
};

// Per-network MSE of a models bundle on a dataset of the same task.
void run_eval(const EvalOptions& o) {
  const LoadedBank loaded = load_bank(o.models);
  const TransitionDataset data = load_dataset(o.data);
  if (data.task != loaded.bank.task())
    throw InputError(fmt::format("{}: the dataset's task does not match the models' in {} ({}; names, bounds and actions must agree)", o.data,
                                 o.models, data.task.difference(loaded.bank.task())));
  const ScaledTransitions t = scaled_transitions(data);
  const int v = loaded.bank.num_actions(), m = loaded.bank.num_state_variables();
  nlohmann::json networks = nlohmann::json::array();
  for (int a = 0; a < v; ++a) {
    const torch::Tensor rows = (t.actions == a).nonzero().squeeze(1);
    const auto n = rows.size(0);
    if (n == 0) throw InputError(fmt::format("{}: action '{}' has no tuples", o.data, data.task.actions[static_cast<std::size_t>(a)]));
    const torch::Tensor predicted = loaded.bank.predict(t.states.index_select(0, rows))[a];  // [n, m]
    const torch::Tensor mse = (predicted - t.next_states.index_select(0, rows)).to(torch::kFloat64).pow(2).mean(0);
    for (int j = 0; j < m; ++j)
      networks.push_back({{"action", data.task.actions[static_cast<std::size_t>(a)]},
                          {"variable", data.task.state_variables[static_cast<std::size_t>(j)].name},
                          {"mse", mse[j].item<double>()},
                          {"n", n}});
  }
  std::cout << nlohmann::json{{"models", o.models}, {"data", o.data}, {"networks", networks}}.dump(2) << std::endl;
}

}  // namespace

void register_models_commands(CLI::App& app, const GlobalOptions& global, CommandTable& table) {
  auto* models = app.add_subcommand("models", "Train, inspect and evaluate the transition networks (one per action x variable)");
  models->require_subcommand(1);

  auto t = std::make_shared<TrainOptions>();
  auto* train = models->add_subcommand("train", "Grid search with k-fold CV, refit, test; writes a TorchScript bundle and a JSON report");
  train->add_option("--data", t->data, "Dataset file from `game data collect` (D_target)")->required();
  train->add_option("--out", t->out, "Models bundle to write (TorchScript, .pt); the report goes beside it as .report.json")->required();
  train->add_option("--grid", t->grid, "Grid JSON (keys: hidden_layers, activations, learning_rates, epochs, batch_size, max_tuples_per_action)");
  train->add_option("--folds", t->folds, "Cross-validation folds (0 = none, for a single setting)")->capture_default_str();
  train->add_option("--test-fraction", t->test_fraction, "Fraction of each action's tuples held out for testing")->capture_default_str();
  table.add(train, [t, &global] { run_train(*t, global); });

  auto path = std::make_shared<std::string>();
  auto* info = models->add_subcommand("info", "Print a models bundle's metadata and per-network test MSE as JSON");
  info->add_option("file", *path, "Models bundle")->required();
  table.add(info, [path] { run_info(*path); });

  auto e = std::make_shared<EvalOptions>();
  auto* eval = models->add_subcommand("eval", "Per-network MSE of a models bundle on a dataset of the same task");
  eval->add_option("--models", e->models, "Models bundle")->required();
  eval->add_option("--data", e->data, "Dataset file")->required();
  table.add(eval, [e] { run_eval(*e); });
}

}  // namespace game::cli
