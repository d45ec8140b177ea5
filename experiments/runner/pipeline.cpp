#include "experiments/runner/pipeline.h"

#include <chrono>
#include <cstdio>
#include <numeric>
#include <optional>
#include <tuple>

#include <fmt/format.h>

#include "data/dataset_bytes.h"
#include "data/dataset_file.h"
#include "distributed/cluster.h"
#include "envs/registry.h"
#include "experiments/runner/report_script.h"
#include "experiments/runner/search_file.h"
#include "experiments/runner/search_objectives.h"
#include "experiments/runner/run_lock.h"
#include "fitness/mapped_fitness.h"
#include "fitness/search_trials.h"
#include "search/searcher_factory.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/memory_budget.h"
#include "util/random.h"
#include "util/seed_streams.h"

namespace game {

namespace fs = std::filesystem;

const IntertaskMapping* TransferAgent::mapping_for(int trial) const {
  if (by_trial()) return &trial_mappings[static_cast<std::size_t>(trial) % trial_mappings.size()];
  return mapping ? &*mapping : nullptr;
}

std::shared_ptr<const TargetStart> TransferAgent::start_for(int trial, const std::shared_ptr<const LoadedAgent>& source,
                                                            const TaskSpec& target_task) const {
  const std::unique_ptr<TransferMethod> transfer = make_transfer_method(method, method_settings);
  const IntertaskMapping* through = mapping_for(trial);
  if (transfer->uses_mapping() != (through != nullptr))
    throw ProgrammingError(fmt::format("agent {}: transfer method '{}' {} a mapping", name, method, through ? "takes no" : "needs"));
  return transfer->prepare(source, target_task, through);
}

nlohmann::json TransferAgent::trial_mapping_ids() const {
  nlohmann::json ids = nlohmann::json::array();
  for (const IntertaskMapping& m : trial_mappings) ids.push_back(m.id());
  return ids;
}

nlohmann::json TransferAgent::identity() const {
  nlohmann::json j = {{"agent", name}, {"method", method}, {"mapping", mapping ? nlohmann::json(mapping->id()) : nlohmann::json(nullptr)}};
  if (by_trial()) j["trial_mappings"] = trial_mapping_ids();
  if (settings.is_object()) j.update(settings);
  return j;
}

std::vector<TransferAgent> TransferDomain::prepare_mapping_agents(const ExperimentData&, std::vector<TransferAgent>) {
  throw ProgrammingError(fmt::format("domain {} cannot transfer through candidate mappings", name()));
}

TransitionDataset TransferDomain::make_target(const ExperimentProgress&) {
  throw ProgrammingError(fmt::format("domain {} has neither a target exploration nor its own D_target", name()));
}

ValueTransfer TransferDomain::value_transfer() const {
  throw InputError(fmt::format("domain {} has no transfer method that offline objectives can judge", name()));
}

namespace {

// What a run will hold at once, bounded before any work: the datasets (the domain's bound) and
// every search file's records (fitness/search_trials.h).
void check_run_memory(const TransferDomain& domain, const std::vector<SearchPlan>& plans) {
  long double record_bytes = 0, trials = 0, values = 0;
  for (const SearchPlan& plan : plans) {
    record_bytes += search_record_bytes(plan.trials, static_cast<long double>(plan.fes));
    trials += plan.trials;
    values += static_cast<long double>(plan.trials) * static_cast<long double>(plan.fes);
  }
  refuse_beyond_memory(domain.dataset_bytes_bound() + record_bytes, "experiment " + domain.name(),
                       fmt::format("datasets at their episodes' step caps, and {:.3g} search trials of {:.3g} trace values", static_cast<double>(trials),
                                   static_cast<double>(values)),
                       "lower the episode counts, search_fes or search_trials");
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// D_source and the source agent, made by the domain on the root unless their files are there
// (the source agent learns while it is recorded: one run, serial work).
void source_stage(TransferDomain& domain, const fs::path& out, const ExperimentProgress& report) {
  const fs::path source_file = out / "d_source.pt", agent_file = out / domain.source_agent_file();
  if (!fs::exists(source_file) || !fs::exists(agent_file)) domain.make_source(source_file, agent_file, report);
}

// Episodes per part of a target exploration: one, so that the parts fill every thread of as
// many ranks as there are episodes (a part's start-up, a fresh task and its rows' bytes, is
// nothing beside an episode). Any size gives the same rows (data/collect.h).
constexpr long kEpisodesPerPart = 1;

// D_target unless its file is there: a random exploration in parts over the threads of every
// rank (each part's rows come back to the root as bytes), joined in episode order on the root;
// or the domain's own make_target on the root. Returns the seconds of it the root worked
// alone: the whole of a make_target, the joining and saving of an exploration.
double target_stage(Cluster& ranks, TransferDomain& domain, const fs::path& out, int threads, const ExperimentProgress& report) {
  const fs::path target_file = out / "d_target.pt";
  if (ranks.broadcast(ranks.is_root() && !fs::exists(target_file) ? "explore" : "").empty()) return 0;
  const std::optional<TargetExploration> exploration = domain.target_exploration();
  auto start = std::chrono::steady_clock::now();
  if (!exploration) {
    on_root(ranks, [&] { save_dataset(target_file.string(), domain.make_target(report)); });
    return seconds_since(start);
  }
  const CollectionPlan& plan = exploration->plan;
  const long parts = exploration_parts(plan, kEpisodesPerPart);
  std::vector<std::size_t> indices(static_cast<std::size_t>(parts));
  std::iota(indices.begin(), indices.end(), std::size_t{0});
  std::vector<TransitionDataset> rows(indices.size());
  const TransitionDataset metadata = dataset_of(exploration->make_process()->spec(), plan);  // what every part shares
  long done = 0;
  report(exploration->stage, 0, parts);
  ranks.run_jobs(
      indices, threads,
      [&](std::size_t part) {
        const std::unique_ptr<DecisionProcess> process = exploration->make_process();
        return rows_to_bytes(collect_part(*process, plan, kEpisodesPerPart, static_cast<long>(part)));
      },
      [&](std::size_t part, const std::string& bytes) {
        rows[part] = rows_from_bytes(bytes, metadata);
        report(exploration->stage, ++done, parts);
      });
  start = std::chrono::steady_clock::now();
  on_root(ranks, [&] { save_dataset(target_file.string(), join_parts(rows)); });
  return seconds_since(start);
}

// Every rank takes part in the grid search (its cross-validation spreads over the ranks); the
// root writes the bundle.
void models_stage(Cluster& ranks, TransferDomain& domain, const fs::path& out, const ExperimentProgress& report) {
  const fs::path models_file = out / "models.pt";
  if (ranks.broadcast(ranks.is_root() && !fs::exists(models_file) ? "train" : "").empty()) return;
  const TrainedBank trained =
      train_transition_bank(load_dataset((out / "d_target.pt").string()), domain.models_options(),
                            [&](const std::string& stage, double done) { report("models: " + stage, static_cast<long>(1000 * done), 1000); });
  on_root(ranks, [&] {
    write_json(out / "models.report.json", trained.report);
    save_bank(models_file.string(), trained.bank, trained.report);
  });
}

// The trials of every plan not yet on disk in one pool over the ranks' threads
// (fitness/search_trials.h), each on its objective (search_objectives.h); the root writes each
// plan's file as its last trial ends, and every rank reads them all back afterwards (the ranks
// beside the root need the best mappings).
std::map<std::string, nlohmann::json> search_stage(Cluster& ranks, const std::vector<SearchPlan>& plans, const TransferDomain& domain,
                                                   const SearchInputs& inputs, const ExperimentProgress& report) {
  const std::uint64_t search_seed = derive_seed(domain.seed(), seed_streams::kSearch);
  auto file_of = [&](const SearchPlan& plan) { return inputs.out / "search" / (plan.name + ".json"); };
  std::vector<std::unique_ptr<Searcher>> searchers;
  std::vector<const SearchPlan*> pending;
  std::vector<SearchTrialsPlan> trials;
  std::vector<int> done(plans.size(), 0);
  for (const SearchPlan& plan : plans) {
    if (!ranks.broadcast(ranks.is_root() && fs::exists(file_of(plan)) ? "done" : "").empty()) continue;
    searchers.push_back(make_searcher(plan.searcher, plan.settings));
    const FitnessFactory objective = plan.objective == kPaperFitness
                                         ? FitnessFactory([&] { return std::make_unique<MappedFitness>(inputs.models, inputs.source); })
                                         : plan_objective(plan, domain, inputs);
    const std::string stage = "search: " + plan.name;
    int* finished = &done[pending.size()];
    report(stage, 0, plan.trials);
    trials.push_back({searchers.back().get(), objective, inputs.source.task, inputs.models.task(), plan.trials, plan.fes, search_seed,
                      [&report, stage, finished, total = plan.trials](int, const nlohmann::json&) { report(stage, ++*finished, total); }});
    pending.push_back(&plan);
  }
  run_search_plans(trials, inputs.threads, [&](std::size_t p, nlohmann::json result) {
    record_objective(result, *pending[p], inputs);
    write_json(file_of(*pending[p]), result);
  });
  std::map<std::string, nlohmann::json> searches;
  for (const SearchPlan& plan : plans) {
    searches[plan.name] = read_json(file_of(plan));
    check_search_file(searches[plan.name], {plan.trials, plan.objective != kPaperFitness, &inputs.fitness}, inputs.source.task, inputs.models.task(),
                      file_of(plan).string());
  }
  return searches;
}

// Whether the trial's file holds its results: this agent's identity, trial and seed, and results
// as the domain writes them. Anything else (unreadable, another agent's, edited values) is run
// again; edited values are said, as the user may want to know why a resume redid work.
bool trial_done(const TransferDomain& domain, const fs::path& file, const nlohmann::json& identity, int trial, std::uint64_t seed) {
  if (!fs::exists(file)) return false;
  nlohmann::json j;
  try {
    j = read_json(file);
    for (const auto& [key, value] : identity.items())
      if (j.at(key) != value) return false;
    if (j.at("trial") != trial || j.at("seed") != seed) return false;
  } catch (const std::exception&) {
    return false;  // unreadable: run it again
  }
  const std::string problem = domain.trial_problem(j);
  if (problem.empty()) return true;
  std::fprintf(stderr, "game: note: %s: %s; running that trial again\n", file.string().c_str(), problem.c_str());
  return false;
}

fs::path trial_file(const fs::path& out, const TransferAgent& agent, int trial) {
  return out / "transfer" / agent.name / fmt::format("trial-{:03d}.json", trial);
}

// Every (agent, trial) not already on disk, over the threads of every rank (the root writes
// each trial's file as it comes in); then, on the root, every trial file, read back.
TrialFiles transfer_stage(Cluster& ranks, const TransferDomain& domain, const std::vector<TransferAgent>& agents, const fs::path& out, int threads,
                          const ExperimentProgress& report) {
  const int trials = domain.transfer_trials();
  const std::size_t jobs = agents.size() * static_cast<std::size_t>(trials);
  auto agent_of = [&](std::size_t index) { return index / static_cast<std::size_t>(trials); };
  auto trial_of = [&](std::size_t index) { return static_cast<int>(index % static_cast<std::size_t>(trials)); };
  std::vector<std::size_t> missing;
  long finished = 0;
  if (ranks.is_root()) {
    for (const auto& agent : agents) create_folder((out / "transfer" / agent.name).string());
    for (std::size_t index = 0; index < jobs; ++index) {
      const TransferAgent& agent = agents[agent_of(index)];
      if (!trial_done(domain, trial_file(out, agent, trial_of(index)), agent.identity(), trial_of(index), domain.trial_seed(trial_of(index))))
        missing.push_back(index);
    }
    finished = static_cast<long>(jobs - missing.size());
  }
  ranks.run_jobs(
      missing, threads,
      [&](std::size_t index) {
        fail_here_for_tests(ranks, "transfer");
        const std::uint64_t seed = domain.trial_seed(trial_of(index));
        const TransferAgent& agent = agents[agent_of(index)];
        nlohmann::json j = agent.identity();
        j.update({{"trial", trial_of(index)}, {"seed", seed}});
        if (agent.by_trial()) j["trial_mapping"] = agent.mapping_for(trial_of(index))->id();  // which of its trials' mappings
        j.update(domain.run_trial(agent_of(index), trial_of(index), seed));
        return j.dump();
      },
      [&](std::size_t index, const std::string& result) {
        const TransferAgent& agent = agents[agent_of(index)];
        write_json(trial_file(out, agent, trial_of(index)), nlohmann::json::parse(result));
        report("transfer: " + agent.name, ++finished, static_cast<long>(jobs));
      });
  TrialFiles files(agents.size());
  if (!ranks.is_root()) return files;
  for (std::size_t a = 0; a < agents.size(); ++a)
    for (int t = 0; t < trials; ++t) files[a].push_back(read_json(trial_file(out, agents[a], t)));
  return files;
}

// Wall seconds of each stage this invocation ran (a resumed run times only what it redid),
// written to OUT/timings.json: a record for the user, never an input.
class StageClock {
 public:
  double since_lap() const { return seconds_since(last_); }
  void lap(const std::string& stage) {
    seconds_[stage] = seconds_since(last_);
    last_ = std::chrono::steady_clock::now();
  }
  const nlohmann::json& seconds() const { return seconds_; }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
  nlohmann::json seconds_ = nlohmann::json::object();
};

}  // namespace

nlohmann::json run_experiment(TransferDomain& domain, const ExperimentOptions& options, const ExperimentProgress& progress) {
  const fs::path out(options.out);
  Cluster& ranks = world();  // one process, or an MPI job's ranks: the root owns the run folder
  const ExperimentProgress report = [&](const std::string& stage, long done, long total) {
    if (progress && ranks.is_root()) progress(stage, done, total);
  };
  const std::vector<SearchPlan> plans = domain.searches();
  check_plan_objectives(plans, domain);
  check_run_memory(domain, plans);
  StageClock clock;
  std::optional<RunFolderLock> lock;  // held by the root until the run ends or fails
  on_root(ranks, [&] {
    lock.emplace(out);
    claim_run_folder(out, {{"experiment", domain.name()}, {"config", domain.config_json()}}, options, {"search", "transfer"});
    source_stage(domain, out, report);
  });
  const double source_seconds = clock.since_lap();
  const double target_root_seconds = target_stage(ranks, domain, out, options.threads, report);
  clock.lap("datasets");
  // The two datasets grow with different settings (source hours, target episodes), which a
  // projection of the run's cost tells apart.
  const double target_seconds = clock.seconds().at("datasets").get<double>() - source_seconds;
  const nlohmann::json dataset_seconds = {{"source", source_seconds}, {"target", target_seconds}};
  models_stage(ranks, domain, out, report);
  clock.lap("models");
  const TransitionDataset source_data = load_dataset((out / "d_source.pt").string());
  const TransitionDataset target_data = load_dataset((out / "d_target.pt").string());
  const LoadedBank models = load_bank((out / "models.pt").string());
  // The run folder's files of the tasks this experiment runs (a swapped file was blamed on a
  // later stage's file, or misread).
  // A registered task by the name its files carry (keepaway-3v2-25x25 is keepaway-3v2); a user's own by its own.
  auto canonical = [](const std::string& name) { return find_task_family(name) ? task_spec(name).name : name; };
  const std::string source_task = canonical(domain.source_task_name()), target_task = canonical(domain.target_task_name());
  for (const auto& [file, task, expected] : {std::tuple<const char*, const TaskSpec*, std::string>{"d_source.pt", &source_data.task, source_task},
                                             {"d_target.pt", &target_data.task, target_task},
                                             {"models.pt", &models.bank.task(), target_task}})
    if (task->name != expected)
      throw IoError(fmt::format("{}: is of task '{}', but this experiment's is '{}' (a file of another run?)", (out / file).string(), task->name, expected));
  MappedFitness fitness(models.bank, source_data);
  auto searches = search_stage(ranks, plans, domain, {models.bank, source_data, target_data, fitness, out, options.threads}, report);
  clock.lap("search");
  const ExperimentData data{out, source_data, target_data, models, fitness, plans, std::move(searches)};

  // Every rank prepares the agents (a domain that tunes them spreads its runs over the ranks,
  // the root writing its files).
  const std::vector<TransferAgent> agents = domain.prepare_agents(data, options, report);
  clock.lap("agents");
  const TrialFiles trials = transfer_stage(ranks, domain, agents, out, options.threads, report);
  clock.lap("transfer");
  if (!ranks.is_root()) return nullptr;
  const nlohmann::json summary = domain.summarize(data, agents, trials);
  write_json(out / "summary.json", summary);
  clock.lap("summary");
  if (!options.report_script.empty()) {
    report("report", 0, 1);
    draw_report(options.report_script, out);
    clock.lap("report");
  }
  // The work the root does alone (D_source, D_target's joining and saving or all of it, the
  // summary and the report) beside the whole: the serial fraction that bounds what more ranks
  // can give (Amdahl), measured.
  nlohmann::json timings = {{"seconds", clock.seconds()}, {"dataset_seconds", dataset_seconds}, {"threads", options.threads}};
  double total = 0, serial = source_seconds + target_root_seconds;
  for (const auto& [stage, seconds] : clock.seconds().items()) {
    total += seconds.get<double>();
    if (stage == "summary" || stage == "report") serial += seconds.get<double>();
  }
  timings["root_only_seconds"] = serial;
  timings["serial_fraction"] = total > 0 ? serial / total : 0.0;
  if (ranks.size() > 1) timings["ranks"] = ranks.size();
  write_json(out / "timings.json", timings);
  return summary;
}

}  // namespace game
