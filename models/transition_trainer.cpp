#include "models/transition_trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <numeric>

#include <ATen/Parallel.h>
#include <torch/torch.h>

#include <fmt/format.h>

#include "data/dataset_tensors.h"
#include "data/split.h"
#include "distributed/cluster.h"
#include "models/batched_fit.h"
#include "rl/task_json.h"
#include "util/errors.h"
#include "util/parallel_jobs.h"
#include "util/random.h"
#include "util/seed_streams.h"

namespace game {

namespace {

// Streams of derive_seed under the training seed.
constexpr std::uint64_t kSplitStream = seed_streams::kSplit, kFoldOrderStream = seed_streams::kFoldOrder, kFoldInitStream = seed_streams::kFoldInit,
                        kRefitOrderStream = seed_streams::kRefitOrder, kRefitInitStream = seed_streams::kRefitInit;

SamplePool pool_of_rows(const ScaledTransitions& t, const RowIndices& rows, std::uint64_t order_seed) {
  const torch::Tensor index = torch::tensor(rows, torch::kInt64);
  return {t.states.index_select(0, index), t.next_states.index_select(0, index), order_seed};
}

// Runs task(i) for i in 0..count-1 on `workers` threads, largest cost first, each thread with
// one LibTorch intra-op thread; the caller's thread count is restored afterwards. Every task's
// result depends only on i, never on the thread or the order, so the outcome is the same as a
// sequential loop's. Why: the networks are tiny, so LibTorch's ops run on one thread anyway
// (below its grain size) or pay OpenMP's fork, join and spin for nothing; whole fits side by
// side use the cores, and nothing spins on a busy machine.
std::vector<std::size_t> largest_first(const std::vector<double>& cost) {
  std::vector<std::size_t> order(cost.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cost[a] > cost[b]; });
  return order;
}

void for_each_parallel(std::size_t count, int workers, const std::vector<double>& cost, const std::function<void(std::size_t)>& task) {
  const std::vector<std::size_t> order = largest_first(cost);
  if (workers <= 1 || count <= 1) {
    for (std::size_t i : order) task(i);
    return;
  }
  const int caller_threads = at::get_num_threads();
  try {
    run_parallel_jobs(count, workers, [&](std::size_t k) {
      at::set_num_threads(1);  // this worker's LibTorch ops: one thread, the fits side by side
      task(order[k]);
    });
  } catch (...) {
    at::set_num_threads(caller_threads);
    throw;
  }
  at::set_num_threads(caller_threads);
}

// Parameters of one network of an architecture: what a fit's steps cost, roughly.
double architecture_cost(const Architecture& a) {
  double cost = 0;
  int in = a.inputs;
  for (int h : a.hidden) {
    cost += static_cast<double>(in + 1) * h;
    in = h;
  }
  return cost + in + 1;
}

nlohmann::json setting_json(const NetworkSetting& s) {
  return {{"hidden", s.hidden}, {"activation", activation_name(s.activation)}, {"learning_rate", s.learning_rate}, {"epochs", s.epochs}};
}

// The refit of a network diverged (its training MSE is not finite at every restart): stop
// before any NaN weights reach a bundle.
[[noreturn]] void throw_diverged(const TaskSpec& task, int action, int variable, const NetworkSetting& chosen) {
  throw InputError(fmt::format("network ({}, {}): the refit diverged (MSE not finite) at its chosen setting {}; lower the learning rates",
                               task.actions[static_cast<std::size_t>(action)], task.state_variables[static_cast<std::size_t>(variable)].name,
                               setting_json(chosen).dump()));
}

}  // namespace

TrainedBank train_transition_bank(const TransitionDataset& data, const TrainerOptions& options, const TrainerProgress& progress) {
  const auto started = std::chrono::steady_clock::now();
  const GridSpec& grid = options.grid;
  grid.validate("grid");
  if (options.folds == 0 && grid.settings() > 1)
    throw InputError(fmt::format("a grid of {} settings needs cross-validation: folds must be >= 2", grid.settings()));
  const int v = data.task.num_actions(), m = data.task.num_state_variables();
  const int folds = options.folds;

  ActionSplit split = split_by_action(data, options.test_fraction, folds, derive_seed(options.seed, kSplitStream), grid.max_tuples_per_action);
  const ScaledTransitions tensors = scaled_transitions(data);

  // Cross-validation pools: (action, fold) -> index a * folds + f.
  std::vector<SamplePool> fold_train, fold_validation;
  for (int a = 0; a < v; ++a)
    for (int f = 0; f < folds; ++f) {
      const auto seed = derive_seed(options.seed, kFoldOrderStream, static_cast<std::uint64_t>(a * folds + f));
      fold_train.push_back(pool_of_rows(tensors, split.fold_training_rows(a, f), seed));
      fold_validation.push_back(pool_of_rows(tensors, split.folds[static_cast<std::size_t>(a)][static_cast<std::size_t>(f)], 0));
    }

  // The work, for progress: CV steps per architecture, then the refit.
  std::vector<Architecture> architectures;
  for (const auto& hidden : grid.hidden_layers)
    for (auto activation : grid.activations) architectures.push_back({m, hidden, activation});
  const int max_epochs = grid.epochs.back();

  // cv[(a * m + j)][setting] = sum over folds of validation MSE; setting = (arch, lr, epoch).
  const std::size_t n_lr = grid.learning_rates.size(), n_ep = grid.epochs.size();
  auto setting_index = [&](std::size_t arch, std::size_t lr, std::size_t ep) { return (arch * n_lr + lr) * n_ep + ep; };
  std::vector<std::vector<double>> cv(static_cast<std::size_t>(v * m), std::vector<double>(architectures.size() * n_lr * n_ep, 0.0));

  long steps_done = 0, steps_total = 0;
  std::vector<std::vector<FitJob>> cv_jobs(architectures.size());
  std::uint64_t job_id = 0;
  for (std::size_t arch = 0; arch < architectures.size() && folds > 0; ++arch) {
    for (int a = 0; a < v; ++a)
      for (int f = 0; f < folds; ++f)
        for (int j = 0; j < m; ++j)
          for (double lr : grid.learning_rates)
            cv_jobs[arch].push_back({a * folds + f, j, lr, max_epochs, derive_seed(options.seed, kFoldInitStream, job_id++)});
  }
  // The units of cross-validation work: one fit per (architecture, action), the action's folds
  // side by side, so a step's activations stay in cache; one fit per architecture instead when
  // some pool is smaller than a minibatch (the minibatch size is the smallest pool's, so
  // splitting would change it).
  std::int64_t smallest_pool = std::numeric_limits<std::int64_t>::max();
  for (const auto& pool : fold_train) smallest_pool = std::min(smallest_pool, pool.size());
  const bool by_action = smallest_pool >= grid.batch_size;
  struct CvUnit {
    std::size_t arch;
    std::vector<FitJob> jobs;
  };
  std::vector<CvUnit> units;
  for (std::size_t arch = 0; arch < architectures.size() && folds > 0; ++arch)
    for (int a = 0; a < (by_action ? v : 1); ++a) {
      CvUnit unit{arch, {}};
      for (const FitJob& job : cv_jobs[arch])
        if (!by_action || job.pool / folds == a) unit.jobs.push_back(job);
      steps_total += fit_steps(fold_train, unit.jobs, grid.batch_size);
      units.push_back(std::move(unit));
    }
  // The refit trains every network once more (in a few batches) on the larger pools: about
  // 1.25 of one architecture's cross-validation, a refit step costing an action's fit's v.
  steps_total += static_cast<long>(static_cast<double>(steps_total) / static_cast<double>(architectures.size()) * 1.25) + 1;
  const long refit_step_weight = by_action ? v : 1;

  // The units side by side (for_each_parallel); each adds to its own cells of cv. Progress
  // counts the steps of every fit under way.
  const int workers = std::max(1, at::get_num_threads());
  std::mutex progress_mutex;
  std::vector<long> fit_progress(std::max(units.size(), architectures.size()), 0);
  auto advance = [&](std::size_t slot, long step, const std::string& stage, double cap) {
    std::lock_guard<std::mutex> lock(progress_mutex);
    fit_progress[slot] = step;
    if (progress) {
      const long done = steps_done + std::accumulate(fit_progress.begin(), fit_progress.end(), 0L);
      progress(stage, std::min(cap, static_cast<double>(done) / static_cast<double>(steps_total)));
    }
  };
  std::vector<double> unit_cost;
  for (const auto& unit : units)
    unit_cost.push_back(architecture_cost(architectures[unit.arch]) * static_cast<double>(unit.jobs.size()) *
                        static_cast<double>(fit_steps(fold_train, unit.jobs, grid.batch_size)));
  const auto fit_jobs = options.batched ? fit_batched : fit_separately;
  auto fit_unit = [&](std::size_t u) {
    const CvUnit& unit = units[u];
    const std::string stage = "cv " + architectures[unit.arch].name();
    FitResult fit = fit_jobs(architectures[unit.arch], fold_train, fold_validation, unit.jobs, {grid.batch_size, grid.epochs, options.engine},
                             [&](long step, long) { advance(u, step, stage, 1.0); });
    advance(u, fit.steps, stage, 1.0);
    return std::move(fit.checkpoint_mse);
  };
  // A unit's validation MSEs [job][epoch checkpoint] into its own cells of cv, in job order.
  auto add_unit = [&](std::size_t u, const std::vector<std::vector<double>>& checkpoint_mse) {
    const CvUnit& unit = units[u];
    for (std::size_t k = 0; k < unit.jobs.size(); ++k) {
      const FitJob& job = unit.jobs[k];
      const int a = job.pool / folds;
      const std::size_t lr = static_cast<std::size_t>(std::find(grid.learning_rates.begin(), grid.learning_rates.end(), job.learning_rate) -
                                                      grid.learning_rates.begin());
      for (std::size_t ep = 0; ep < n_ep; ++ep)
        cv[static_cast<std::size_t>(a * m + job.target)][setting_index(unit.arch, lr, ep)] += checkpoint_mse[k][ep];
    }
  };
  Cluster& ranks = world();
  if (ranks.size() == 1) {
    for_each_parallel(units.size(), workers, unit_cost, [&](std::size_t u) { add_unit(u, fit_unit(u)); });
  } else {
    // Over the MPI job's ranks, largest first, one LibTorch thread a fit as above; the MSEs
    // travel as JSON (exact for doubles) and add up in the same order, so cv is the same.
    const int caller_threads = at::get_num_threads();
    at::set_num_threads(1);
    ranks.run_jobs(
        largest_first(unit_cost), workers, [&](std::size_t u) { return nlohmann::json(fit_unit(u)).dump(); },
        [&](std::size_t u, const std::string& mse) { add_unit(u, nlohmann::json::parse(mse).get<std::vector<std::vector<double>>>()); });
    at::set_num_threads(caller_threads);
    if (!ranks.is_root()) return {};  // the refit is the root's
  }
  steps_done += std::accumulate(fit_progress.begin(), fit_progress.end(), 0L);
  std::fill(fit_progress.begin(), fit_progress.end(), 0L);

  // Choose per network; refit grouped by architecture on each action's whole training part.
  std::vector<NetworkReport> reports(static_cast<std::size_t>(v * m));
  std::vector<SamplePool> refit_train, test;
  for (int a = 0; a < v; ++a) {
    refit_train.push_back(
        pool_of_rows(tensors, split.train[static_cast<std::size_t>(a)], derive_seed(options.seed, kRefitOrderStream, static_cast<std::uint64_t>(a))));
    test.push_back(pool_of_rows(tensors, split.test[static_cast<std::size_t>(a)], 0));
  }
  std::map<std::size_t, std::vector<int>> outputs_by_arch;
  nlohmann::json cv_table = nlohmann::json::array();
  for (int out = 0; out < v * m; ++out) {
    const auto& scores = cv[static_cast<std::size_t>(out)];
    // A setting whose training diverged (its CV MSE not finite) is never chosen; one that
    // diverged everywhere stops the grid naming the network.
    std::size_t best = scores.size();
    for (std::size_t s = 0; s < scores.size(); ++s)
      if (std::isfinite(scores[s]) && (best == scores.size() || scores[s] < scores[best])) best = s;
    if (best == scores.size() && folds > 0)
      throw InputError(fmt::format("network ({}, {}): training diverged (MSE not finite) at every grid setting; lower the learning rates",
                                   data.task.actions[static_cast<std::size_t>(out / m)],
                                   data.task.state_variables[static_cast<std::size_t>(out % m)].name));
    if (best == scores.size()) best = 0;  // no CV: the grid's one setting
    const std::size_t arch = best / (n_lr * n_ep), lr = (best / n_ep) % n_lr, ep = best % n_ep;
    NetworkReport& r = reports[static_cast<std::size_t>(out)];
    r.action = out / m;
    r.variable = out % m;
    r.chosen = {architectures[arch].hidden, architectures[arch].activation, grid.learning_rates[lr], grid.epochs[ep]};
    r.cv_mse = folds > 0 ? scores[best] / folds : std::numeric_limits<double>::quiet_NaN();
    r.train_samples = static_cast<long>(split.train[static_cast<std::size_t>(r.action)].size());
    r.test_samples = static_cast<long>(split.test[static_cast<std::size_t>(r.action)].size());
    outputs_by_arch[arch].push_back(out);
    for (std::size_t s = 0; s < scores.size() && folds > 0; ++s) {
      const std::size_t sa = s / (n_lr * n_ep), sl = (s / n_ep) % n_lr, se = s % n_ep;
      cv_table.push_back({{"action", data.task.actions[static_cast<std::size_t>(r.action)]},
                          {"variable", data.task.state_variables[static_cast<std::size_t>(r.variable)].name},
                          {"hidden", architectures[sa].hidden},
                          {"activation", activation_name(architectures[sa].activation)},
                          {"learning_rate", grid.learning_rates[sl]},
                          {"epochs", grid.epochs[se]},
                          {"cv_mse", scores[s] / folds}});
    }
  }

  // The refit trains `refit_restarts` initialisations of each network side by side and keeps
  // the one with the lowest MSE on its training data: a single unlucky start (dead ReLUs in a
  // small net) otherwise spoils a setting that cross-validation found good.
  const int restarts = grid.refit_restarts;
  // One refit per chosen architecture, side by side like the cross-validation; the groups keep
  // the architectures' order.
  std::vector<std::pair<std::size_t, std::vector<int>>> refits(outputs_by_arch.begin(), outputs_by_arch.end());
  std::vector<BankGroup> groups(refits.size());
  std::vector<double> refit_cost;
  for (const auto& [arch, outputs] : refits) refit_cost.push_back(architecture_cost(architectures[arch]) * static_cast<double>(outputs.size()));
  for_each_parallel(refits.size(), workers, refit_cost, [&](std::size_t slot) {
    const std::size_t arch = refits[slot].first;
    const std::vector<int>& outputs = refits[slot].second;
    std::vector<FitJob> jobs;
    for (int out : outputs)
      for (int r = 0; r < restarts; ++r) {
        const auto& chosen = reports[static_cast<std::size_t>(out)].chosen;
        jobs.push_back({out / m, out % m, chosen.learning_rate, chosen.epochs,
                        derive_seed(options.seed, kRefitInitStream, static_cast<std::uint64_t>(out * restarts + r))});
      }
    const std::string stage = "refit " + architectures[arch].name();
    const FitResult fit = fit_jobs(architectures[arch], refit_train, {}, jobs, {grid.batch_size, {}, options.engine},
                                   [&](long step, long) { advance(slot, step * refit_step_weight, stage, 0.999); });
    std::vector<int> pool_of, target_of;
    for (const auto& job : jobs) {
      pool_of.push_back(job.pool);
      target_of.push_back(job.target);
    }
    const auto train_mse = networks_mse(fit.networks, refit_train, pool_of, target_of);
    std::vector<std::int64_t> kept;
    for (std::size_t i = 0; i < outputs.size(); ++i) {
      std::size_t best = i * static_cast<std::size_t>(restarts);
      for (std::size_t k = best + 1; k < (i + 1) * static_cast<std::size_t>(restarts); ++k)
        if (std::isfinite(train_mse[k]) && !(train_mse[best] <= train_mse[k])) best = k;  // a finite MSE beats a diverged one
      if (!std::isfinite(train_mse[best])) throw_diverged(data.task, outputs[i] / m, outputs[i] % m, reports[static_cast<std::size_t>(outputs[i])].chosen);
      kept.push_back(static_cast<std::int64_t>(best));
    }
    StackedMlp networks = fit.networks.select(torch::tensor(kept, torch::kInt64));
    std::vector<int> kept_pool, kept_target;
    for (auto k : kept) {
      kept_pool.push_back(pool_of[static_cast<std::size_t>(k)]);
      kept_target.push_back(target_of[static_cast<std::size_t>(k)]);
    }
    const auto test_mse = networks_mse(networks, test, kept_pool, kept_target);
    for (std::size_t i = 0; i < outputs.size(); ++i) reports[static_cast<std::size_t>(outputs[i])].test_mse = test_mse[i];
    groups[slot] = {std::move(networks), outputs};
  });
  if (progress) progress("done", 1.0);

  TrainedBank trained{TransitionBank(data.task, std::move(groups)), reports, {}};
  nlohmann::json networks = nlohmann::json::array();
  for (const auto& r : reports)
    networks.push_back({{"action", data.task.actions[static_cast<std::size_t>(r.action)]},
                        {"variable", data.task.state_variables[static_cast<std::size_t>(r.variable)].name},
                        {"chosen", setting_json(r.chosen)},
                        {"cv_mse", std::isnan(r.cv_mse) ? nlohmann::json(nullptr) : nlohmann::json(r.cv_mse)},
                        {"test_mse", r.test_mse},
                        {"test_one_minus_mse", 1.0 - r.test_mse},
                        {"train_samples", r.train_samples},
                        {"test_samples", r.test_samples}});
  trained.report = {{"task", task_to_json(data.task)},
                    {"dataset", {{"tuples", data.size()}, {"seed", data.seed}, {"collection", data.collection}, {"episodes", data.episodes}}},
                    {"grid", grid_to_json(grid)},
                    {"folds", folds},
                    {"test_fraction", options.test_fraction},
                    {"seed", options.seed},
                    {"seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count()},
                    {"networks", networks},
                    {"cv_results", cv_table}};
  return trained;
}

}  // namespace game
