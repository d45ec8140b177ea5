#include "experiments/runner/keepaway_entry.h"

#include <algorithm>

#include "experiments/runner/keepaway_domain.h"

namespace game {

namespace {

constexpr int kJumpEpisodes = 100;  // the episodes behind a trial's jump_start_seconds

// The sampled windowed curve (every curve_step_hours) padded with its last value to max_hours.
double curve_area(const BenefitSpec& spec, const nlohmann::json& trial) {
  auto seconds = trial.at("curve_seconds").get<std::vector<double>>();
  const auto points = static_cast<std::size_t>(spec.max_hours / spec.curve_step_hours + 1e-9);
  if (seconds.empty()) return trial.at("jump_start_seconds").get<double>();
  seconds.resize(std::max(points, seconds.size()), seconds.back());
  seconds.resize(std::max<std::size_t>(points, 1));
  return mean_of(seconds);
}

}  // namespace

DomainEntry keepaway_entry() {
  DomainEntry entry{"keepaway",
                    "3v2 -> 4v3 Keepaway: datasets, 76 networks, GAME / GAME-RMHC, CMAC transfer trials, Table II, Figures 2 and 4",
                    "experiments/keepaway.json",
                    "results/keepaway",
                    "keepaway_experiment_report.py",
                    domain_from_config<KeepawayExperimentConfig, KeepawayDomain>(),
                    {}};  // its benefit, below
  // Its trials are hours long: fewer of them, candidates around the searched mappings, a
  // longer rollout and the searchers' full budget.
  entry.h5_defaults = [](H5Config& c) {
    c.trials = 5;
    c.strategy = "perturb";
    c.rollout_horizon = 300;
    c.search_fes = 2000;
  };
  DomainBenefit& benefit = entry.benefit;
  benefit.of_trial = [](const BenefitSpec& spec, const nlohmann::json& trial) {
    return TrialBenefit{trial.at("hours").get<double>(), !trial.at("hours_to_threshold").is_null(), trial.at("jump_start_seconds").get<double>(),
                        curve_area(spec, trial)};
  };
  // Its trials record only the first 100 episodes' mean, whatever `episodes` says: that mean,
  // and those episodes' simulated hours.
  benefit.early_look = [](const nlohmann::json& trial, int) {
    const double seconds = trial.at("jump_start_seconds").get<double>();
    const double n = std::min<double>(kJumpEpisodes, trial.at("episodes").get<double>());
    return EarlyLook{seconds, n * seconds / 3600.0};
  };
  benefit.performance_sign = 1;
  return entry;
}

}  // namespace game
