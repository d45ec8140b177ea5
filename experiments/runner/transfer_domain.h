#pragma once
// One domain of the paper's experiment (Mountain Car, Keepaway, a test's toy): what the
// generic pipeline (pipeline.h) cannot know. The pipeline runs the stages and owns the run
// folder; a domain says how its datasets are made, which networks and searchers to fit and
// run, which target agents learn (the transfer method, the hand-coded mapping, controls), how
// one transfer trial runs, and what its summary reports (time measure, threshold, hypotheses).
//
// The stages, in order, each skipped on resume when its file exists:
//   source   make_source: D_source (OUT/d_source.pt) and the source agent (OUT/source_agent_file())
//   target   target_exploration, collected over the ranks' threads, or make_target: D_target (OUT/d_target.pt)
//   models   the target's transition networks, trained on D_target (OUT/models.pt)
//   search   every SearchPlan, `trials` trials of `fes` FEs (OUT/search/NAME.json)
//   agents   prepare_agents: the target agents (a domain may tune them, writing its own files)
//   transfer transfer_trials() trials of every agent (OUT/transfer/AGENT/trial-NNN.json)
//   summary  summarize (OUT/summary.json), then the report script.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "data/collect.h"
#include "data/transition_dataset.h"
#include "envs/decision_process.h"
#include "experiments/runner/run_folder.h"
#include "fitness/mapped_fitness.h"
#include "mapping/intertask_mapping.h"
#include "models/bank_file.h"
#include "models/transition_trainer.h"
#include "objectives/objective_factory.h"
#include "rl/agent_file.h"
#include "transfer/transfer_method.h"

namespace game {

// One target agent of the transfer trials.
struct TransferAgent {
  std::string name;
  std::string method;                                  // a registered transfer method (transfer/transfer_method.h)
  std::optional<IntertaskMapping> mapping;             // none: the agent uses no mapping
  std::vector<std::string> found_by;                   // searchers whose best mapping it is
  double fitness = 0;                                  // the mapping's offline fitness
  nlohmann::json settings = nlohmann::json::object();  // what else identifies its trials
  // A searcher's agent over its trials (set in place of `mapping`): transfer trial k uses
  // trial_mappings[k mod size], the best mapping of search trial k mod size.
  std::vector<IntertaskMapping> trial_mappings = {};
  // The method's own settings (make_transfer_method); a domain puts them in `settings` too, so
  // that they identify the trials.
  nlohmann::json method_settings = nlohmann::json::object();

  bool by_trial() const { return !trial_mappings.empty(); }
  // The mapping transfer trial `trial` uses (nullptr: none).
  const IntertaskMapping* mapping_for(int trial) const;
  // Its method's start for transfer trial `trial` from `source` (InputError: they do not fit;
  // ProgrammingError: a mapping given to a method that takes none, or none to one that does).
  std::shared_ptr<const TargetStart> start_for(int trial, const std::shared_ptr<const LoadedAgent>& source, const TaskSpec& target_task) const;
  nlohmann::json trial_mapping_ids() const;  // trial_mappings' ids, in order
  // What a trial file must hold to count as this agent's: name, method, mapping(s), settings.
  nlohmann::json identity() const;
};

struct SearchPlan {
  std::string name;                 // the config's key, its row, file (OUT/search/NAME.json) and agent: "rmhc", "rmhc@discriminative"
  std::string searcher;             // a registered name (search/searcher_factory.h)
  std::string objective = kPaperFitness;  // what it maximises (objectives/objective_factory.h)
  nlohmann::json settings = nlohmann::json::object();
  int trials = 1;
  long fes = 0;
};

// The domain's transfer method as offline objectives judge it (transfer/transferred_values.h).
struct ValueTransfer {
  std::string method;                                  // a registered transfer method
  nlohmann::json settings = nlohmann::json::object();  // its settings, as the domain's trials use them
};

// D_target as a random exploration (data/collect.h): episodes that are independent work, which
// the pipeline collects in parts over the threads of every rank.
struct TargetExploration {
  std::function<std::unique_ptr<DecisionProcess>()> make_process;  // the target task, one per part
  CollectionPlan plan;                                              // episodes, seed, transition kind
  std::string stage;                                                // its progress line
};

// What the stages made, for the domain's later steps.
struct ExperimentData {
  std::filesystem::path out;
  const TransitionDataset& source;
  const TransitionDataset& target;
  const LoadedBank& models;
  MappedFitness& fitness;
  std::vector<SearchPlan> plans;
  std::map<std::string, nlohmann::json> searches;  // by searcher name
};

// trials[agent][trial]: every trial file, in agent and trial order.
using TrialFiles = std::vector<std::vector<nlohmann::json>>;

class TransferDomain {
 public:
  virtual ~TransferDomain() = default;

  virtual std::string name() const = 0;            // "mountain-car"
  virtual nlohmann::json config_json() const = 0;  // identifies the run folder with name()
  virtual std::uint64_t seed() const = 0;

  virtual std::string source_agent_file() const = 0;  // in OUT
  // The registered names of its source and target tasks: what the run folder's datasets must be of.
  virtual std::string source_task_name() const = 0;
  virtual std::string target_task_name() const = 0;
  virtual void make_source(const std::filesystem::path& dataset, const std::filesystem::path& agent, const ExperimentProgress& progress) = 0;
  // D_target: a random exploration (collected in parts), or when there is none, the root's make_target.
  virtual std::optional<TargetExploration> target_exploration() const { return std::nullopt; }
  virtual TransitionDataset make_target(const ExperimentProgress& progress);
  virtual TrainerOptions models_options() const = 0;
  virtual std::vector<SearchPlan> searches() const = 0;

  // Called on every rank of an MPI job (distributed/cluster.h), which must all end with the
  // same agents: work spread over the ranks is collective, files are the root's to write.
  virtual std::vector<TransferAgent> prepare_agents(const ExperimentData& data, const ExperimentOptions& options,
                                                    const ExperimentProgress& progress) = 0;
  virtual int transfer_trials() const = 0;
  // Trial k of every agent uses the same seed (common random numbers across agents).
  virtual std::uint64_t trial_seed(int trial) const { return seed() + static_cast<std::uint64_t>(trial); }
  // Runs trial `trial` of agent `agent` (an index into prepare_agents' list) from `seed`: the
  // trial's results, which the pipeline files with the agent's identity. Called from several
  // threads at once.
  virtual nlohmann::json run_trial(std::size_t agent, int trial, std::uint64_t seed) const = 0;
  // What is wrong with a trial's results read back from its file on --resume ("" when they are
  // what run_trial writes): a trial file edited into other values is run again rather than
  // summarised (record_fields.h).
  virtual std::string trial_problem(const nlohmann::json& trial) const = 0;

  virtual nlohmann::json summarize(const ExperimentData& data, const std::vector<TransferAgent>& agents, const TrialFiles& trials) const = 0;

  // For studies over many mappings (the H5 study, h5_study.h): in place of prepare_agents'
  // list, one agent per candidate (name, mapping, found_by and fitness filled in) transferring
  // through it by the domain's own method, ready for run_trial (the hand-coded mapping is the
  // task family's, mapping/intertask_mapping.h). A domain without it throws ProgrammingError.
  virtual std::vector<TransferAgent> prepare_mapping_agents(const ExperimentData& data, std::vector<TransferAgent> candidates);
  // How the source agent's values reach the target, for searchers whose objective judges the
  // transferred values (transferred-value, model-rollout). A domain without one throws InputError.
  virtual ValueTransfer value_transfer() const;
  // An upper bound on what the datasets will hold in memory, in bytes (0: not estimated), so a
  // config whose counts cannot fit is refused before any work (util/memory_budget.h).
  virtual long double dataset_bytes_bound() const { return 0; }
  // The keys of config_json() that shape only the transfer trials (their count, threshold, cap,
  // learning settings): what a study over this domain's finished run (h5 --from) may change
  // while it reuses the run's datasets, models and searches.
  virtual std::vector<std::string> trial_only_keys() const = 0;
};

}  // namespace game
