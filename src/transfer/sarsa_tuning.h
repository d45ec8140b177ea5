#pragma once
// Tuning a target agent's Sarsa(lambda) settings as the paper did ("each transfer learning agent
// was re-tuned using the same parameter ranges", each setting evaluated for 250 episodes): every
// setting of a small grid is scored on a handful of tuning seeds, kept apart from the trial
// seeds so that the trials that report results never took part in choosing them, and the
// setting with the lowest mean score (mean steps per episode) wins; ties go to the first in
// grid order. All settings see the same seeds (common random numbers).

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "rl/sarsa_lambda.h"

namespace game {

// The most (setting, seed) runs one agent's tuning grid may take: 100,000 runs of the main
// job's 250 episodes are days of work, and more is a value typed wrong, refused before it starts.
inline constexpr double kMaxTuningRuns = 100000;

struct SarsaGrid {
  std::vector<double> alpha{0.1, 0.2, 0.5, 0.75};
  std::vector<double> lambda{0.5, 0.9, 0.99};
  std::vector<double> epsilon;  // empty: the base settings' epsilon only
  int seeds = 3;                // tuning seeds per setting
  int episodes = 250;           // episodes per (setting, seed)

  // Throws InputError naming `origin` and the field: an empty list, a value out of range
  // (checked as SarsaSettings does), seeds or episodes below 1, more than kMaxTuningRuns runs.
  void validate(const std::string& origin, const SarsaSettings& base) const;
};

// The grid's settings, alpha-major, then lambda, then epsilon; the other fields from `base`.
std::vector<SarsaSettings> grid_settings(const SarsaSettings& base, const SarsaGrid& grid);

// `count` seeds from `seed`'s tuning stream, none of them in `avoid` (the trial seeds).
std::vector<std::uint64_t> tuning_seeds(std::uint64_t seed, int count, const std::vector<std::uint64_t>& avoid);

struct GridPoint {
  SarsaSettings settings;
  std::vector<double> scores;  // one per tuning seed
  double mean = 0;
};

struct TuningResult {
  std::vector<GridPoint> points;  // in grid order
  std::size_t best = 0;
};

// Lower is better: the mean steps per episode of one agent with `settings` on `seed`.
using SettingScore = std::function<double(const SarsaSettings& settings, std::uint64_t seed)>;
// Runs job(0) .. job(count - 1), in any order and on any threads; empty: one after another.
using JobRunner = std::function<void(std::size_t count, const std::function<void(std::size_t)>& job)>;

// Every (setting, seed) pair is one job, so a caller's runner can spread them over threads;
// the result does not depend on the order they run in.
TuningResult tune_sarsa(const SarsaSettings& base, const SarsaGrid& grid, const std::vector<std::uint64_t>& seeds, const SettingScore& score,
                        const JobRunner& run_jobs = {});

}  // namespace game
