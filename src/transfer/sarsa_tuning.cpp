#include "transfer/sarsa_tuning.h"

#include <algorithm>

#include <fmt/format.h>

#include "util/errors.h"
#include "util/random.h"
#include "util/seed_streams.h"

namespace game {

namespace {

constexpr std::uint64_t kTuningStream = seed_streams::kTuning;

}  // namespace

void SarsaGrid::validate(const std::string& origin, const SarsaSettings& base) const {
  for (const auto& [name, values] : {std::pair<const char*, const std::vector<double>*>{"alpha", &alpha}, {"lambda", &lambda}})
    if (values->empty()) throw InputError(fmt::format("{}: tuning.{} must list at least one value", origin, name));
  if (seeds < 1) throw InputError(fmt::format("{}: tuning.seeds must be >= 1, got {}", origin, seeds));
  if (episodes < 1) throw InputError(fmt::format("{}: tuning.episodes must be >= 1, got {}", origin, episodes));
  // The work, estimated before any of it is listed: every agent runs settings x seeds runs.
  const long double settings = static_cast<long double>(alpha.size()) * static_cast<long double>(lambda.size()) *
                               static_cast<long double>(std::max<std::size_t>(epsilon.size(), 1));
  const long double runs = settings * seeds;
  if (runs > kMaxTuningRuns)
    throw InputError(fmt::format("{}: tuning: {:.4g} settings x {} seeds = {:.4g} runs of {} episodes per agent ({:.3g} episodes), more than the "
                                 "{:.0f} runs a tuning grid may take; list fewer values or seeds",
                                 origin, static_cast<double>(settings), seeds, static_cast<double>(runs), episodes,
                                 static_cast<double>(runs * episodes), kMaxTuningRuns));
  // A value listed twice runs its settings twice and ties with itself.
  for (const auto& [name, values] :
       {std::pair<const char*, const std::vector<double>*>{"alpha", &alpha}, {"lambda", &lambda}, {"epsilon", &epsilon}}) {
    std::vector<double> sorted = *values;
    std::sort(sorted.begin(), sorted.end());
    if (const auto twice = std::adjacent_find(sorted.begin(), sorted.end()); twice != sorted.end())
      throw InputError(fmt::format("{}: tuning.{} lists {} twice", origin, name, *twice));
  }
  for (const SarsaSettings& s : grid_settings(base, *this)) {
    try {
      s.validate();
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: tuning: {}", origin, e.what()));
    }
  }
}

std::vector<SarsaSettings> grid_settings(const SarsaSettings& base, const SarsaGrid& grid) {
  const std::vector<double> epsilons = grid.epsilon.empty() ? std::vector<double>{base.epsilon} : grid.epsilon;
  std::vector<SarsaSettings> settings;
  for (double alpha : grid.alpha)
    for (double lambda : grid.lambda)
      for (double epsilon : epsilons) {
        SarsaSettings s = base;
        s.alpha = alpha;
        s.lambda = lambda;
        s.epsilon = epsilon;
        settings.push_back(s);
      }
  return settings;
}

std::vector<std::uint64_t> tuning_seeds(std::uint64_t seed, int count, const std::vector<std::uint64_t>& avoid) {
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t i = 0; static_cast<int>(seeds.size()) < count; ++i) {
    const std::uint64_t s = derive_seed(seed, kTuningStream, i);
    if (std::find(avoid.begin(), avoid.end(), s) == avoid.end() && std::find(seeds.begin(), seeds.end(), s) == seeds.end()) seeds.push_back(s);
  }
  return seeds;
}

TuningResult tune_sarsa(const SarsaSettings& base, const SarsaGrid& grid, const std::vector<std::uint64_t>& seeds, const SettingScore& score,
                        const JobRunner& run_jobs) {
  if (seeds.empty()) throw InputError("tuning: no tuning seeds");
  TuningResult result;
  for (const SarsaSettings& s : grid_settings(base, grid)) result.points.push_back({s, std::vector<double>(seeds.size()), 0});
  // Job i: setting i / seeds, seed i % seeds; each writes its own slot.
  const auto job = [&](std::size_t i) {
    GridPoint& point = result.points[i / seeds.size()];
    point.scores[i % seeds.size()] = score(point.settings, seeds[i % seeds.size()]);
  };
  const std::size_t count = result.points.size() * seeds.size();
  if (run_jobs)
    run_jobs(count, job);
  else
    for (std::size_t i = 0; i < count; ++i) job(i);
  for (std::size_t p = 0; p < result.points.size(); ++p) {
    GridPoint& point = result.points[p];
    double sum = 0;
    for (double x : point.scores) sum += x;
    point.mean = sum / static_cast<double>(point.scores.size());
    if (point.mean < result.points[result.best].mean) result.best = p;
  }
  return result;
}

}  // namespace game
