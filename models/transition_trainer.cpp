#include "models/transition_trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <numeric>
#include <optional>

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

// The fits' progress, as one fraction of all the work: the steps of the stages done, plus
// those of every fit under way (one slot a fit), each fit reporting from its own thread.
class FitProgress {
 public:
  FitProgress(const TrainerProgress& report, std::size_t slots) : report_(report), under_way_(slots, 0) {}
  void add_to_total(long steps) { total_ += steps; }
  long total() const { return total_; }
  void advance(std::size_t slot, long step, const std::string& stage, double cap) {
    std::lock_guard<std::mutex> lock(mutex_);
    under_way_[slot] = step;
    if (!report_) return;
    const long done = done_ + std::accumulate(under_way_.begin(), under_way_.end(), 0L);
    report_(stage, std::min(cap, static_cast<double>(done) / static_cast<double>(total_)));
  }
  // The fits under way are done: their steps join the finished ones.
  void finish_stage() {
    done_ += std::accumulate(under_way_.begin(), under_way_.end(), 0L);
    std::fill(under_way_.begin(), under_way_.end(), 0L);
  }

 private:
  const TrainerProgress& report_;
  std::mutex mutex_;
  std::vector<long> under_way_;
  long done_ = 0, total_ = 0;
};

// One call of train_transition_bank, in its named steps: the split and pools, the
// cross-validation's units of work, the CV itself (over the ranks), the choice of each network's
// setting, the refit of the chosen settings, and the report.
class BankTraining {
 public:
  BankTraining(const TransitionDataset& data, const TrainerOptions& options, const TrainerProgress& progress)
      : data_(data),
        options_(options),
        grid_(options.grid),
        v_(data.task.num_actions()),
        m_(data.task.num_state_variables()),
        folds_(options.folds),
        split_(split_by_action(data, options.test_fraction, folds_, derive_seed(options.seed, kSplitStream), grid_.max_tuples_per_action)),
        tensors_(scaled_transitions(data)),
        fit_jobs_(options.batched ? fit_batched : fit_separately) {
    for (const auto& hidden : grid_.hidden_layers)
      for (auto activation : grid_.activations) architectures_.push_back({m_, hidden, activation});
    make_fold_pools();
    plan_cross_validation();
    progress_.emplace(progress, std::max(units_.size(), architectures_.size() * static_cast<std::size_t>(grid_.refit_restarts)));
    for (const CvUnit& unit : units_) progress_->add_to_total(fit_steps(fold_train_, unit.jobs, grid_.batch_size));
    // The refit trains every network once more (in a few batches) on the larger pools: about
    // 1.25 of one architecture's cross-validation, a refit step costing an action's fit's v.
    progress_->add_to_total(static_cast<long>(static_cast<double>(progress_->total()) / static_cast<double>(architectures_.size()) * 1.25) + 1);
  }

  // Each step is collective under MPI: every rank takes part (distributed/cluster.h).
  // The cross-validation's units over the ranks' threads; the root's cv holds every MSE.
  void cross_validate();
  // The lowest-CV setting of every network, chosen by the root and told to every rank, grouped
  // by architecture; the CV table (the root's).
  void choose_settings();
  // The chosen settings refit on each action's whole training part (one unit an architecture,
  // over the ranks' threads), and their test MSEs; the groups on the root, none elsewhere.
  std::vector<BankGroup> refit();
  TrainedBank result(std::vector<BankGroup> groups, std::chrono::steady_clock::time_point started) const;

 private:
  struct CvUnit {
    std::size_t arch;
    std::vector<FitJob> jobs;
  };
  std::size_t setting_index(std::size_t arch, std::size_t lr, std::size_t ep) const {
    return (arch * grid_.learning_rates.size() + lr) * grid_.epochs.size() + ep;
  }
  void make_fold_pools();
  void plan_cross_validation();
  std::vector<std::vector<double>> fit_unit(std::size_t u);
  void add_unit(std::size_t u, const std::vector<std::vector<double>>& checkpoint_mse);
  std::vector<std::size_t> best_settings() const;
  void take_settings(const std::vector<std::size_t>& best);
  struct Refit {
    BankGroup group;
    std::vector<double> test_mse;  // of group.outputs, in order
  };
  struct RestartFit {
    StackedMlp networks;           // one restart of an architecture's networks, in its outputs' order
    std::vector<double> train_mse;  // of each
  };
  RestartFit refit_restart(std::size_t slot, std::size_t arch, const std::vector<int>& outputs, int restart);
  Refit keep_best(std::size_t arch, const std::vector<int>& outputs, const std::vector<RestartFit>& fits) const;

  const TransitionDataset& data_;
  const TrainerOptions& options_;
  const GridSpec& grid_;
  const int v_, m_, folds_;
  ActionSplit split_;
  const ScaledTransitions tensors_;
  decltype(&fit_batched) fit_jobs_;
  const int workers_ = std::max(1, at::get_num_threads());
  std::vector<Architecture> architectures_;
  std::vector<SamplePool> fold_train_, fold_validation_;  // (action, fold) -> a * folds + f
  std::vector<CvUnit> units_;
  std::optional<FitProgress> progress_;
  long refit_step_weight_ = 1;  // progress steps a refit step counts for
  // cv_[a * m + j][setting] = sum over folds of validation MSE; setting = (arch, lr, epoch).
  std::vector<std::vector<double>> cv_;
  std::vector<NetworkReport> reports_;
  std::map<std::size_t, std::vector<int>> outputs_by_arch_;
  nlohmann::json cv_table_ = nlohmann::json::array();
  std::vector<SamplePool> refit_train_, test_;
};

void BankTraining::make_fold_pools() {
  for (int a = 0; a < v_; ++a)
    for (int f = 0; f < folds_; ++f) {
      const auto seed = derive_seed(options_.seed, kFoldOrderStream, static_cast<std::uint64_t>(a * folds_ + f));
      fold_train_.push_back(pool_of_rows(tensors_, split_.fold_training_rows(a, f), seed));
      fold_validation_.push_back(pool_of_rows(tensors_, split_.folds[static_cast<std::size_t>(a)][static_cast<std::size_t>(f)], 0));
    }
}

// The units of cross-validation work: one fit per (architecture, action), the action's folds
// side by side, so a step's activations stay in cache; one fit per architecture instead when
// some pool is smaller than a minibatch (the minibatch size is the smallest pool's, so
// splitting would change it).
void BankTraining::plan_cross_validation() {
  const int max_epochs = grid_.epochs.back();
  std::vector<std::vector<FitJob>> cv_jobs(architectures_.size());
  std::uint64_t job_id = 0;
  for (std::size_t arch = 0; arch < architectures_.size() && folds_ > 0; ++arch)
    for (int a = 0; a < v_; ++a)
      for (int f = 0; f < folds_; ++f)
        for (int j = 0; j < m_; ++j)
          for (double lr : grid_.learning_rates)
            cv_jobs[arch].push_back({a * folds_ + f, j, lr, max_epochs, derive_seed(options_.seed, kFoldInitStream, job_id++)});
  std::int64_t smallest_pool = std::numeric_limits<std::int64_t>::max();
  for (const auto& pool : fold_train_) smallest_pool = std::min(smallest_pool, pool.size());
  const bool by_action = smallest_pool >= grid_.batch_size;
  refit_step_weight_ = by_action ? v_ : 1;
  for (std::size_t arch = 0; arch < architectures_.size() && folds_ > 0; ++arch)
    for (int a = 0; a < (by_action ? v_ : 1); ++a) {
      CvUnit unit{arch, {}};
      for (const FitJob& job : cv_jobs[arch])
        if (!by_action || job.pool / folds_ == a) unit.jobs.push_back(job);
      units_.push_back(std::move(unit));
    }
  cv_.assign(static_cast<std::size_t>(v_ * m_), std::vector<double>(architectures_.size() * grid_.learning_rates.size() * grid_.epochs.size(), 0.0));
}
std::vector<std::vector<double>> BankTraining::fit_unit(std::size_t u) {
  const CvUnit& unit = units_[u];
  const std::string stage = "cv " + architectures_[unit.arch].name();
  FitResult fit = fit_jobs_(architectures_[unit.arch], fold_train_, fold_validation_, unit.jobs, {grid_.batch_size, grid_.epochs, options_.engine},
                            [&](long step, long) { progress_->advance(u, step, stage, 1.0); });
  progress_->advance(u, fit.steps, stage, 1.0);
  return std::move(fit.checkpoint_mse);
}

// A unit's validation MSEs [job][epoch checkpoint] into its own cells of cv, in job order.
void BankTraining::add_unit(std::size_t u, const std::vector<std::vector<double>>& checkpoint_mse) {
  const CvUnit& unit = units_[u];
  for (std::size_t k = 0; k < unit.jobs.size(); ++k) {
    const FitJob& job = unit.jobs[k];
    const int a = job.pool / folds_;
    const std::size_t lr =
        static_cast<std::size_t>(std::find(grid_.learning_rates.begin(), grid_.learning_rates.end(), job.learning_rate) - grid_.learning_rates.begin());
    for (std::size_t ep = 0; ep < grid_.epochs.size(); ++ep)
      cv_[static_cast<std::size_t>(a * m_ + job.target)][setting_index(unit.arch, lr, ep)] += checkpoint_mse[k][ep];
  }
}

// The units side by side (for_each_parallel); each adds to its own cells of cv.
void BankTraining::cross_validate() {
  std::vector<double> unit_cost;
  for (const auto& unit : units_)
    unit_cost.push_back(architecture_cost(architectures_[unit.arch]) * static_cast<double>(unit.jobs.size()) *
                        static_cast<double>(fit_steps(fold_train_, unit.jobs, grid_.batch_size)));
  Cluster& ranks = world();
  if (ranks.size() == 1) {
    for_each_parallel(units_.size(), workers_, unit_cost, [&](std::size_t u) { add_unit(u, fit_unit(u)); });
  } else {
    // Over the MPI job's ranks, largest first, one LibTorch thread a fit as above; the MSEs
    // travel as JSON (exact for doubles) and add up in the same order, so cv is the same.
    const int caller_threads = at::get_num_threads();
    at::set_num_threads(1);
    ranks.run_jobs(
        largest_first(unit_cost), workers_, [&](std::size_t u) { return nlohmann::json(fit_unit(u)).dump(); },
        [&](std::size_t u, const std::string& mse) { add_unit(u, nlohmann::json::parse(mse).get<std::vector<std::vector<double>>>()); });
    at::set_num_threads(caller_threads);
  }
  progress_->finish_stage();
}

void BankTraining::choose_settings() {
  for (int a = 0; a < v_; ++a) {
    refit_train_.push_back(pool_of_rows(tensors_, split_.train[static_cast<std::size_t>(a)],
                                        derive_seed(options_.seed, kRefitOrderStream, static_cast<std::uint64_t>(a))));
    test_.push_back(pool_of_rows(tensors_, split_.test[static_cast<std::size_t>(a)], 0));
  }
  Cluster& ranks = world();
  std::vector<std::size_t> best;
  on_root(ranks, [&] { best = best_settings(); });
  if (ranks.size() > 1) best = nlohmann::json::parse(ranks.broadcast(nlohmann::json(best).dump())).get<std::vector<std::size_t>>();
  take_settings(best);
}

// The root's choice: each network's lowest mean CV MSE. A setting whose training diverged (its
// CV MSE not finite) is never chosen; one that diverged everywhere stops the grid naming the
// network.
std::vector<std::size_t> BankTraining::best_settings() const {
  std::vector<std::size_t> chosen;
  for (int out = 0; out < v_ * m_; ++out) {
    const auto& scores = cv_[static_cast<std::size_t>(out)];
    std::size_t best = scores.size();
    for (std::size_t s = 0; s < scores.size(); ++s)
      if (std::isfinite(scores[s]) && (best == scores.size() || scores[s] < scores[best])) best = s;
    if (best == scores.size() && folds_ > 0)
      throw InputError(fmt::format("network ({}, {}): training diverged (MSE not finite) at every grid setting; lower the learning rates",
                                   data_.task.actions[static_cast<std::size_t>(out / m_)],
                                   data_.task.state_variables[static_cast<std::size_t>(out % m_)].name));
    chosen.push_back(best == scores.size() ? 0 : best);  // no CV: the grid's one setting
  }
  return chosen;
}

void BankTraining::take_settings(const std::vector<std::size_t>& best) {
  const std::size_t n_lr = grid_.learning_rates.size(), n_ep = grid_.epochs.size();
  reports_.assign(static_cast<std::size_t>(v_ * m_), {});
  const bool with_table = world().is_root();  // the CV table goes in the root's report only; the other ranks' cv is empty
  for (int out = 0; out < v_ * m_; ++out) {
    const auto& scores = cv_[static_cast<std::size_t>(out)];
    const std::size_t chosen = best[static_cast<std::size_t>(out)];
    const std::size_t arch = chosen / (n_lr * n_ep), lr = (chosen / n_ep) % n_lr, ep = chosen % n_ep;
    NetworkReport& r = reports_[static_cast<std::size_t>(out)];
    r.action = out / m_;
    r.variable = out % m_;
    r.chosen = {architectures_[arch].hidden, architectures_[arch].activation, grid_.learning_rates[lr], grid_.epochs[ep]};
    r.cv_mse = folds_ > 0 ? scores[chosen] / folds_ : std::numeric_limits<double>::quiet_NaN();
    r.train_samples = static_cast<long>(split_.train[static_cast<std::size_t>(r.action)].size());
    r.test_samples = static_cast<long>(split_.test[static_cast<std::size_t>(r.action)].size());
    outputs_by_arch_[arch].push_back(out);
    for (std::size_t s = 0; s < scores.size() && folds_ > 0 && with_table; ++s) {
      const std::size_t sa = s / (n_lr * n_ep), sl = (s / n_ep) % n_lr, se = s % n_ep;
      cv_table_.push_back({{"action", data_.task.actions[static_cast<std::size_t>(r.action)]},
                           {"variable", data_.task.state_variables[static_cast<std::size_t>(r.variable)].name},
                           {"hidden", architectures_[sa].hidden},
                           {"activation", activation_name(architectures_[sa].activation)},
                           {"learning_rate", grid_.learning_rates[sl]},
                           {"epochs", grid_.epochs[se]},
                           {"cv_mse", scores[s] / folds_}});
    }
  }
}

// The refit trains `refit_restarts` initialisations of each network and keeps the one with the
// lowest MSE on its training data: a single unlucky start (dead ReLUs in a small net) otherwise
// spoils a setting that cross-validation found good. Each restart of an architecture's networks
// is a fit of its own (a job for any thread or rank): a network's arithmetic does not depend on
// the networks fitted beside it, so the bundle is the one that fitting the restarts side by side
// gave, bit for bit (checked on the MC and Keepaway main jobs' models).
BankTraining::RestartFit BankTraining::refit_restart(std::size_t slot, std::size_t arch, const std::vector<int>& outputs, int restart) {
  const int restarts = grid_.refit_restarts;
  std::vector<FitJob> jobs;
  std::vector<int> pool_of, target_of;
  for (int out : outputs) {
    const auto& chosen = reports_[static_cast<std::size_t>(out)].chosen;
    jobs.push_back({out / m_, out % m_, chosen.learning_rate, chosen.epochs,
                    derive_seed(options_.seed, kRefitInitStream, static_cast<std::uint64_t>(out * restarts + restart))});
    pool_of.push_back(out / m_);
    target_of.push_back(out % m_);
  }
  const std::string stage = "refit " + architectures_[arch].name();
  FitResult fit = fit_jobs_(architectures_[arch], refit_train_, {}, jobs, {grid_.batch_size, {}, options_.engine},
                            [&](long step, long) { progress_->advance(slot, step * refit_step_weight_ / restarts, stage, 0.999); });
  std::vector<double> train_mse = networks_mse(fit.networks, refit_train_, pool_of, target_of);
  return {std::move(fit.networks), std::move(train_mse)};
}

// Of each network, the restart with the lowest training MSE (the first of equals; a finite MSE
// beats a diverged one), and its test MSE.
BankTraining::Refit BankTraining::keep_best(std::size_t arch, const std::vector<int>& outputs, const std::vector<RestartFit>& fits) const {
  StackedMlp networks(architectures_[arch], static_cast<std::int64_t>(outputs.size()));
  std::vector<int> pool_of, target_of;
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    std::size_t best = 0;
    for (std::size_t r = 1; r < fits.size(); ++r)
      if (std::isfinite(fits[r].train_mse[i]) && !(fits[best].train_mse[i] <= fits[r].train_mse[i])) best = r;
    if (!std::isfinite(fits[best].train_mse[i])) throw_diverged(data_.task, outputs[i] / m_, outputs[i] % m_, reports_[static_cast<std::size_t>(outputs[i])].chosen);
    networks.flat()[static_cast<std::int64_t>(i)].copy_(fits[best].networks.flat()[static_cast<std::int64_t>(i)]);
    pool_of.push_back(outputs[i] / m_);
    target_of.push_back(outputs[i] % m_);
  }
  std::vector<double> test_mse = networks_mse(networks, test_, pool_of, target_of);
  return {{std::move(networks), outputs}, std::move(test_mse)};
}

// A refit restart as text for the root: the networks' parameters and training MSEs (a float or
// double goes through JSON exactly; a diverged MSE as null).
std::string restart_text(const StackedMlp& networks, const std::vector<double>& train_mse) {
  const torch::Tensor flat = networks.flat().to(torch::kFloat).contiguous();
  nlohmann::json mse = nlohmann::json::array();
  for (double e : train_mse) mse.push_back(std::isfinite(e) ? nlohmann::json(e) : nlohmann::json(nullptr));
  return nlohmann::json{{"flat", std::vector<float>(flat.data_ptr<float>(), flat.data_ptr<float>() + flat.numel())}, {"train_mse", mse}}.dump();
}

// Every (chosen architecture, restart) fit side by side like the cross-validation, over the
// threads of every rank; then, on the root, each network's best restart. The groups keep the
// architectures' order.
std::vector<BankGroup> BankTraining::refit() {
  const std::vector<std::pair<std::size_t, std::vector<int>>> refits(outputs_by_arch_.begin(), outputs_by_arch_.end());
  const auto restarts = static_cast<std::size_t>(grid_.refit_restarts);
  std::vector<std::vector<RestartFit>> fits(refits.size(), std::vector<RestartFit>(restarts));
  std::vector<double> cost;  // of job slot * restarts + r
  for (const auto& [arch, outputs] : refits)
    for (std::size_t r = 0; r < restarts; ++r) cost.push_back(architecture_cost(architectures_[arch]) * static_cast<double>(outputs.size()));
  auto fit_job = [&](std::size_t job) {
    return refit_restart(job, refits[job / restarts].first, refits[job / restarts].second, static_cast<int>(job % restarts));
  };
  Cluster& ranks = world();
  if (ranks.size() == 1) {
    for_each_parallel(cost.size(), workers_, cost, [&](std::size_t job) { fits[job / restarts][job % restarts] = fit_job(job); });
  } else {
    // Over the ranks, as the cross-validation: the same fits, so the same networks.
    const int caller_threads = at::get_num_threads();
    at::set_num_threads(1);
    ranks.run_jobs(
        largest_first(cost), workers_,
        [&](std::size_t job) {
          const RestartFit fit = fit_job(job);
          return restart_text(fit.networks, fit.train_mse);
        },
        [&](std::size_t job, const std::string& text) {
          const auto j = nlohmann::json::parse(text);
          const auto& outputs = refits[job / restarts].second;
          RestartFit fit{StackedMlp(architectures_[refits[job / restarts].first], static_cast<std::int64_t>(outputs.size())), {}};
          fit.networks.flat().copy_(torch::tensor(j.at("flat").get<std::vector<float>>()).view_as(fit.networks.flat()));
          for (const auto& e : j.at("train_mse")) fit.train_mse.push_back(e.is_null() ? std::numeric_limits<double>::quiet_NaN() : e.get<double>());
          fits[job / restarts][job % restarts] = std::move(fit);
        });
    at::set_num_threads(caller_threads);
    if (!ranks.is_root()) return {};
  }
  std::vector<BankGroup> groups(refits.size());
  std::vector<double> group_cost;
  for (std::size_t slot = 0; slot < refits.size(); ++slot) group_cost.push_back(cost[slot * restarts]);
  for_each_parallel(refits.size(), workers_, group_cost, [&](std::size_t slot) {  // slots hold disjoint outputs: safe from several threads
    Refit refit = keep_best(refits[slot].first, refits[slot].second, fits[slot]);
    for (std::size_t i = 0; i < refit.test_mse.size(); ++i) reports_[static_cast<std::size_t>(refit.group.outputs[i])].test_mse = refit.test_mse[i];
    groups[slot] = std::move(refit.group);
  });
  return groups;
}

TrainedBank BankTraining::result(std::vector<BankGroup> groups, std::chrono::steady_clock::time_point started) const {
  TrainedBank trained{TransitionBank(data_.task, std::move(groups)), reports_, {}};
  nlohmann::json networks = nlohmann::json::array();
  for (const auto& r : reports_)
    networks.push_back({{"action", data_.task.actions[static_cast<std::size_t>(r.action)]},
                        {"variable", data_.task.state_variables[static_cast<std::size_t>(r.variable)].name},
                        {"chosen", setting_json(r.chosen)},
                        {"cv_mse", std::isnan(r.cv_mse) ? nlohmann::json(nullptr) : nlohmann::json(r.cv_mse)},
                        {"test_mse", r.test_mse},
                        {"test_one_minus_mse", 1.0 - r.test_mse},
                        {"train_samples", r.train_samples},
                        {"test_samples", r.test_samples}});
  trained.report = {{"task", task_to_json(data_.task)},
                    {"dataset", {{"tuples", data_.size()}, {"seed", data_.seed}, {"collection", data_.collection}, {"episodes", data_.episodes}}},
                    {"grid", grid_to_json(grid_)},
                    {"folds", folds_},
                    {"test_fraction", options_.test_fraction},
                    {"seed", options_.seed},
                    {"seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count()},
                    {"networks", networks},
                    {"cv_results", cv_table_}};
  return trained;
}

}  // namespace

TrainedBank train_transition_bank(const TransitionDataset& data, const TrainerOptions& options, const TrainerProgress& progress) {
  const auto started = std::chrono::steady_clock::now();
  options.grid.validate("grid");
  if (options.folds == 0 && options.grid.settings() > 1)
    throw InputError(fmt::format("a grid of {} settings needs cross-validation: folds must be >= 2", options.grid.settings()));
  BankTraining training(data, options, progress);
  training.cross_validate();
  training.choose_settings();
  std::vector<BankGroup> groups = training.refit();
  if (!world().is_root()) return {};
  if (progress) progress("done", 1.0);
  return training.result(std::move(groups), started);
}

}  // namespace game
