#include "experiments/runner/pipeline.h"

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <mutex>

#include <fmt/format.h>

#include "data/dataset_file.h"
#include "fitness/search_trials.h"
#include "search/searcher_factory.h"
#include "util/errors.h"
#include "util/parallel_jobs.h"
#include "util/random.h"
#include "util/seed_streams.h"

namespace game {

namespace fs = std::filesystem;

nlohmann::json TransferAgent::identity() const {
  nlohmann::json j = {{"agent", name}, {"method", method}, {"mapping", mapping ? nlohmann::json(mapping->id()) : nlohmann::json(nullptr)}};
  if (settings.is_object()) j.update(settings);
  return j;
}

std::vector<TransferAgent> TransferDomain::prepare_mapping_agents(const ExperimentData&, std::vector<TransferAgent>) {
  throw ProgrammingError(fmt::format("domain {} cannot transfer through candidate mappings", name()));
}

namespace {

// The datasets: each made by the domain unless its file is there.
void dataset_stages(TransferDomain& domain, const fs::path& out, const ExperimentProgress& report) {
  const fs::path source_file = out / "d_source.pt", agent_file = out / domain.source_agent_file(), target_file = out / "d_target.pt";
  if (!fs::exists(source_file) || !fs::exists(agent_file)) domain.make_source(source_file, agent_file, report);
  if (!fs::exists(target_file)) save_dataset(target_file.string(), domain.make_target(report));
}

void models_stage(TransferDomain& domain, const fs::path& out, const TransitionDataset& target_data, const ExperimentProgress& report) {
  const fs::path models_file = out / "models.pt";
  if (fs::exists(models_file)) return;
  const TrainedBank trained = train_transition_bank(target_data, domain.models_options(), [&](const std::string& stage, double done) {
    report("models: " + stage, static_cast<long>(1000 * done), 1000);
  });
  write_json(out / "models.report.json", trained.report);
  save_bank(models_file.string(), trained.bank, trained.report);
}

std::map<std::string, nlohmann::json> search_stage(const std::vector<SearchPlan>& plans, const fs::path& out, std::uint64_t seed,
                                                   const TransitionBank& bank, const TransitionDataset& source, int threads,
                                                   const ExperimentProgress& report) {
  std::map<std::string, nlohmann::json> searches;
  const std::uint64_t search_seed = derive_seed(seed, seed_streams::kSearch);
  for (const SearchPlan& plan : plans) {
    const auto searcher = make_searcher(plan.searcher, plan.settings);
    const std::string stage = "search: " + plan.searcher;
    report(stage, 0, plan.trials);
    int done = 0;
    searches[plan.searcher] = stage_json(out / "search" / (plan.searcher + ".json"), [&] {
      return run_search_trials(
          *searcher, bank, source, plan.trials, plan.fes, search_seed, [&](int, const SearchResult&) { report(stage, ++done, plan.trials); },
          threads);
    });
  }
  return searches;
}

bool trial_done(const fs::path& file, const nlohmann::json& identity, int trial, std::uint64_t seed) {
  if (!fs::exists(file)) return false;
  try {
    const nlohmann::json j = read_json(file);
    for (const auto& [key, value] : identity.items())
      if (j.at(key) != value) return false;
    return j.at("trial") == trial && j.at("seed") == seed;
  } catch (const std::exception&) {
    return false;  // unreadable: run it again
  }
}

fs::path trial_file(const fs::path& out, const TransferAgent& agent, int trial) {
  return out / "transfer" / agent.name / fmt::format("trial-{:03d}.json", trial);
}

// Every (agent, trial) not already on disk, over the threads; then every trial file, read back.
TrialFiles transfer_stage(const TransferDomain& domain, const std::vector<TransferAgent>& agents, const fs::path& out, int threads,
                          const ExperimentProgress& report) {
  const int trials = domain.transfer_trials();
  for (const auto& agent : agents) fs::create_directories(out / "transfer" / agent.name);
  const std::size_t jobs = agents.size() * static_cast<std::size_t>(trials);
  std::atomic<long> finished{0};
  std::mutex report_mutex;
  run_parallel_jobs(jobs, threads, [&](std::size_t index) {
    const std::size_t a = index / static_cast<std::size_t>(trials);
    const int trial = static_cast<int>(index % static_cast<std::size_t>(trials));
    const TransferAgent& agent = agents[a];
    const std::uint64_t seed = domain.trial_seed(trial);
    const nlohmann::json identity = agent.identity();
    const fs::path file = trial_file(out, agent, trial);
    if (!trial_done(file, identity, trial, seed)) {
      nlohmann::json j = identity;
      j.update({{"trial", trial}, {"seed", seed}});
      j.update(domain.run_trial(a, seed));
      write_json(file, j);
    }
    const long done = ++finished;
    std::lock_guard<std::mutex> lock(report_mutex);
    report("transfer: " + agent.name, done, static_cast<long>(jobs));
  });
  TrialFiles files(agents.size());
  for (std::size_t a = 0; a < agents.size(); ++a)
    for (int t = 0; t < trials; ++t) files[a].push_back(read_json(trial_file(out, agents[a], t)));
  return files;
}

void draw_report(const std::string& script, const fs::path& out) {
  const std::string command = fmt::format("/usr/bin/python3 '{}' '{}'", script, out.string());
  if (std::system(command.c_str()) != 0)
    throw IoError(fmt::format("{}: the report could not be drawn ({} failed; is python3-matplotlib installed?)", out.string(), command));
}

// Wall seconds of each stage this invocation ran (a resumed run times only what it redid),
// written to OUT/timings.json: a record for the user, never an input.
class StageClock {
 public:
  void lap(const std::string& stage) {
    const auto now = std::chrono::steady_clock::now();
    seconds_[stage] = std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }
  const nlohmann::json& seconds() const { return seconds_; }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
  nlohmann::json seconds_ = nlohmann::json::object();
};

}  // namespace

nlohmann::json run_experiment(TransferDomain& domain, const ExperimentOptions& options, const ExperimentProgress& progress) {
  const fs::path out(options.out);
  claim_run_folder(out, {{"experiment", domain.name()}, {"config", domain.config_json()}}, options, {"search", "transfer"});
  const ExperimentProgress report = [&](const std::string& stage, long done, long total) {
    if (progress) progress(stage, done, total);
  };
  StageClock clock;
  dataset_stages(domain, out, report);
  clock.lap("datasets");
  const TransitionDataset source_data = load_dataset((out / "d_source.pt").string());
  const TransitionDataset target_data = load_dataset((out / "d_target.pt").string());
  models_stage(domain, out, target_data, report);
  clock.lap("models");
  const LoadedBank models = load_bank((out / "models.pt").string());
  const std::vector<SearchPlan> plans = domain.searches();
  auto searches = search_stage(plans, out, domain.seed(), models.bank, source_data, options.threads, report);
  clock.lap("search");
  MappedFitness fitness(models.bank, source_data);
  const ExperimentData data{out, source_data, target_data, models, fitness, plans, std::move(searches)};

  const std::vector<TransferAgent> agents = domain.prepare_agents(data, options, report);
  clock.lap("agents");
  const TrialFiles trials = transfer_stage(domain, agents, out, options.threads, report);
  clock.lap("transfer");
  const nlohmann::json summary = domain.summarize(data, agents, trials);
  write_json(out / "summary.json", summary);
  write_json(out / "timings.json", {{"seconds", clock.seconds()}, {"threads", options.threads}});
  if (!options.report_script.empty()) {
    report("report", 0, 1);
    draw_report(options.report_script, out);
  }
  return summary;
}

}  // namespace game
