#include "experiments/runner/mountain_car_entry.h"

#include <algorithm>

#include "experiments/runner/mountain_car_domain.h"

namespace game {

namespace {

double mean_steps(const nlohmann::json& trial, int episodes) {
  const auto steps = trial.at("steps").get<std::vector<double>>();
  const std::size_t n = std::min(steps.size(), static_cast<std::size_t>(episodes));
  return mean_of(std::vector<double>(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(n)));
}

}  // namespace

DomainEntry mountain_car_entry() {
  DomainEntry entry{"mountain-car",
                    "MC2D -> MC3D: datasets, models, GAME / GAME-RMHC / MASTER, transfer trials, statistics, report",
                    "experiments/mountain_car.json",
                    "results/mc",
                    "mountain_car_report.py",
                    domain_from_config<MountainCarExperimentConfig, MountainCarDomain>(),
                    {}};  // its benefit, below
  DomainBenefit& benefit = entry.benefit;
  benefit.of_trial = [](const BenefitSpec& spec, const nlohmann::json& trial) {
    return TrialBenefit{trial.at("steps_to_threshold").get<double>(), !trial.at("episodes_to_threshold").is_null(),
                        mean_steps(trial, spec.jump_episodes), mean_steps(trial, spec.auc_episodes)};
  };
  // The first episodes' mean steps (fewer is better) and their steps.
  benefit.early_look = [](const nlohmann::json& trial, int episodes) {
    const double mean = mean_steps(trial, episodes);
    const auto steps = trial.at("steps").get<std::vector<double>>();
    return EarlyLook{-mean, mean * static_cast<double>(std::min(steps.size(), static_cast<std::size_t>(episodes)))};
  };
  benefit.performance_sign = -1;
  return entry;
}

}  // namespace game
