#pragma once
// What a search plan maximises in the experiment's search stage: the paper's fitness, or
// another offline score (SearchPlan::objective, objectives/objective_factory.h) made fresh per
// trial from the run folder's datasets, networks and source agent through the domain's own
// transfer method. A plan on another objective keeps the paper's fitness of every trial beside
// its score ("paper_fitness"), so its row in Tables I/II and its transfer agent report the
// same fitness as every other searcher's.

#include <filesystem>
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "data/transition_dataset.h"
#include "experiments/runner/transfer_domain.h"
#include "fitness/search_trials.h"
#include "models/transition_bank.h"
#include "transfer/transferred_values.h"

namespace game {

struct SearchInputs {
  const TransitionBank& models;
  const TransitionDataset& source;
  const TransitionDataset& target;
  MappedFitness& fitness;  // the paper's, on models and source: scores other objectives' finds
  std::filesystem::path out;  // the run folder (its source agent file)
  int threads = 1;
};

// The source agent (OUT/source_agent_file()) carried into `target` by the domain's own transfer
// method (TransferDomain::value_transfer()): what the transferred-value and model-rollout
// objectives judge, for the searches and the H5 study alike.
std::shared_ptr<const TransferredValues> domain_transferred_values(const TransferDomain& domain, const std::filesystem::path& out,
                                                                   const TaskSpec& target);

// Refuses (InputError) a plan whose objective needs a transfer method the domain lacks: called
// before the first stage, so a config cannot fail after hours of work.
void check_plan_objectives(const std::vector<SearchPlan>& plans, const TransferDomain& domain);

// The plan's objective, one per trial; refuses (InputError) a plan whose objective the domain
// cannot score, before any trial.
FitnessFactory plan_objective(const SearchPlan& plan, const TransferDomain& domain, const SearchInputs& inputs);

// Adds "objective" to a search file and, for an objective other than the paper's fitness,
// "paper_fitness" to each of its trials.
void record_objective(nlohmann::json& search, const SearchPlan& plan, const SearchInputs& inputs);

// A trial's paper fitness: "paper_fitness" where its search had another objective, else "fitness".
double paper_fitness(const nlohmann::json& trial);

}  // namespace game
