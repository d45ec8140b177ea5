#include "experiments/runner/search_objectives.h"

#include <memory>

#include "fitness/mapped_fitness.h"
#include "mapping/intertask_mapping.h"
#include "objectives/objective_factory.h"
#include "rl/agent_file.h"
#include "util/random.h"
#include "util/seed_streams.h"

namespace game {

void check_plan_objectives(const std::vector<SearchPlan>& plans, const TransferDomain& domain) {
  for (const SearchPlan& plan : plans)
    if (objective_needs_transfer(plan.objective)) domain.value_transfer();
}

std::shared_ptr<const TransferredValues> domain_transferred_values(const TransferDomain& domain, const std::filesystem::path& out,
                                                                   const TaskSpec& target) {
  const ValueTransfer how = domain.value_transfer();
  auto source = std::make_shared<const LoadedAgent>(load_agent((out / domain.source_agent_file()).string()));
  return std::make_shared<const TransferredValues>(source, target, how.method, how.settings);
}

FitnessFactory plan_objective(const SearchPlan& plan, const TransferDomain& domain, const SearchInputs& inputs) {
  std::shared_ptr<const TransferredValues> transfer;
  if (objective_needs_transfer(plan.objective)) transfer = domain_transferred_values(domain, inputs.out, inputs.models.task());
  ObjectiveSettings settings;
  settings.seed = derive_seed(domain.seed(), seed_streams::kSearchObjective);
  // settings.threads stays 1: the trials already run side by side on the threads (run_search_trials).
  const ObjectiveInputs objective_inputs{inputs.models, inputs.source, &inputs.target, transfer};
  const std::string objective = plan.objective;
  make_objective(objective, objective_inputs, settings);  // refuses a bad input now, not in a trial
  return [objective, objective_inputs, settings] { return make_objective(objective, objective_inputs, settings); };
}

void record_objective(nlohmann::json& search, const SearchPlan& plan, const SearchInputs& inputs) {
  search["objective"] = plan.objective;
  if (plan.objective == kPaperFitness) return;
  for (auto& trial : search["trials"])
    trial["paper_fitness"] = inputs.fitness.fitness(IntertaskMapping{trial["state"].get<std::vector<int>>(), trial["action"].get<std::vector<int>>()});
}

double paper_fitness(const nlohmann::json& trial) { return trial.value("paper_fitness", trial["fitness"].get<double>()); }

}  // namespace game
