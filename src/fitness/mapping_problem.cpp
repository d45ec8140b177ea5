#include "fitness/mapping_problem.h"

#include <fmt/format.h>

#include "data/dataset_file.h"
#include "util/errors.h"

namespace game {

MappingProblem load_mapping_problem(const std::string& models_path, const std::string& source_path) {
  MappingProblem p{load_bank(models_path), load_dataset(source_path)};
  check_mapping_pair(p.source.task, p.models.bank.task(), source_path, models_path);
  return p;
}

void check_mapping_pair(const TaskSpec& source, const TaskSpec& target, const std::string& source_label, const std::string& models_label) {
  if (source.name == target.name)
    throw InputError(fmt::format("{} and {} are both for '{}': the source dataset must come from the source task and the models from the target task",
                                 source_label, models_label, source.name));
}

nlohmann::json pairs_json(MappedFitness& fitness, const IntertaskMapping& mapping) {
  nlohmann::json pairs = nlohmann::json::array();
  for (const auto& p : fitness.pairs(mapping))
    pairs.push_back({{"action", fitness.target_task().actions[static_cast<std::size_t>(p.target_action)]},
                     {"variable", fitness.target_task().state_variables[static_cast<std::size_t>(p.target_variable)].name},
                     {"mse", p.mse},
                     {"n", p.n}});
  return pairs;
}

}  // namespace game
