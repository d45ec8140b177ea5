#include "fitness/search_trials.h"

#include <numeric>

#include <fmt/format.h>

#include "distributed/cluster.h"
#include "fitness/mapped_fitness.h"
#include "util/memory_budget.h"
#include "util/random.h"
#include "util/seed_streams.h"

namespace game {

void refuse_oversized_search(long trials, long fes, const std::string& what, const std::string& remedy) {
  refuse_beyond_memory(search_record_bytes(static_cast<long double>(trials), static_cast<long double>(fes)), what, fmt::format("{} trials' records with a trace value per FE, {} FEs each", trials, fes),
                       remedy);
}

namespace {

// Trial t's record: its seed, best mapping and counters (search_trials.h).
nlohmann::json trial_record(const SearchResult& r, std::uint64_t trial_seed, const TaskSpec& source, const TaskSpec& target) {
  nlohmann::json record = {{"seed", trial_seed},
                           {"state", r.best.state},
                           {"action", r.best.action},
                           {"names", mapping_names_json(r.best, source, target)},
                           {"description", describe(r.best, source, target)},
                           {"fitness", r.fitness},
                           {"fes", r.fes},
                           {"comparisons", r.comparisons},
                           {"fes_to_best", r.fes_to_best},
                           {"comparisons_to_best", r.comparisons_to_best},
                           {"network_tuples", r.network_tuples},
                           {"network_tuples_to_best", r.network_tuples_to_best},
                           {"seconds", r.seconds},
                           {"trace", r.trace}};
  if (!r.action_scores.empty()) {
    double sum = 0;
    std::size_t n = 0;
    for (const auto& row : r.action_scores)
      for (double score : row) sum += score, ++n;
    record["action_scores"] = r.action_scores;
    record["mean_action_score"] = sum / static_cast<double>(n);
  }
  if (!r.archive.empty()) {
    nlohmann::json archive = nlohmann::json::array();
    for (const ArchiveCell& cell : r.archive)
      archive.push_back({{"descriptors", cell.descriptors},
                         {"state", cell.elite.state},
                         {"action", cell.elite.action},
                         {"names", mapping_names_json(cell.elite, source, target)},
                         {"fitness", cell.fitness}});
    record["archive"] = archive;
  }
  return record;
}

}  // namespace

nlohmann::json run_search_trials(const Searcher& searcher, const TransitionBank& target_models, const TransitionDataset& source_data, int trials,
                                 long fes, std::uint64_t seed, const TrialDone& on_trial, int threads) {
  const FitnessFactory make_fitness = [&] { return std::make_unique<MappedFitness>(target_models, source_data); };
  return run_search_trials(searcher, make_fitness, source_data.task, target_models.task(), trials, fes, seed, on_trial, threads);
}

nlohmann::json run_search_trials(const Searcher& searcher, const FitnessFactory& make_fitness, const TaskSpec& source, const TaskSpec& target,
                                 int trials, long fes, std::uint64_t seed, const TrialDone& on_trial, int threads) {
  auto trial_seed_of = [&](std::size_t t) { return derive_seed(seed, seed_streams::kSearchTrial, static_cast<std::uint64_t>(t)); };
  // Trials side by side on the threads of every rank (each its own fitness and cache); the
  // results do not depend on the thread or rank count, only the trials' wall times do.
  std::vector<std::size_t> indices(static_cast<std::size_t>(std::max(trials, 0)));
  std::iota(indices.begin(), indices.end(), std::size_t{0});
  nlohmann::json records = nlohmann::json::array();
  for (std::size_t t = 0; t < indices.size(); ++t) records.push_back(nullptr);
  Cluster& ranks = world();
  ranks.run_jobs(
      indices, threads,
      [&](std::size_t t) {
        const std::unique_ptr<MappingFitness> fitness = make_fitness();
        return trial_record(searcher.run(*fitness, fes, trial_seed_of(t)), trial_seed_of(t), source, target).dump();
      },
      [&](std::size_t t, const std::string& result) {
        records[t] = nlohmann::json::parse(result);
        if (on_trial) on_trial(static_cast<int>(t), records[t]);
      });
  if (!ranks.is_root()) return nullptr;
  return {{"algorithm", searcher.name()},
          {"settings", searcher.settings_json()},
          {"fes", fes},
          {"source_task", source.name},
          {"target_task", target.name},
          {"seed", seed},
          {"trials", records}};
}

}  // namespace game
