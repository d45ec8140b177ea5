#include "objectives/objective_factory.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "fitness/mapped_fitness.h"
#include "objectives/bank_step_model.h"
#include "objectives/discriminative_fitness.h"
#include "objectives/model_rollout_score.h"
#include "objectives/rollout_task.h"
#include "objectives/transferred_value_score.h"
#include "rl/learning_defaults.h"
#include "util/errors.h"

namespace game {

const std::vector<std::string>& objective_names() {
  static const std::vector<std::string> names{kPaperFitness, "discriminative", "transferred-value", "model-rollout"};
  return names;
}

bool objective_needs_transfer(const std::string& name) { return name == "transferred-value" || name == "model-rollout"; }

std::unique_ptr<MappingFitness> make_objective(const std::string& name, const ObjectiveInputs& in, const ObjectiveSettings& settings) {
  if (name == kPaperFitness) {
    auto f = std::make_unique<MappedFitness>(in.models, in.source);
    f->set_threads(settings.threads);
    return f;
  }
  if (name == "discriminative") {
    auto f = std::make_unique<DiscriminativeFitness>(in.models, in.source);
    f->paper().set_threads(settings.threads);
    return f;
  }
  if (!objective_needs_transfer(name))
    throw InputError(fmt::format("unknown objective '{}' (known: {})", name, fmt::join(objective_names(), ", ")));
  if (!in.target || !in.transfer) throw InputError(fmt::format("objective '{}' needs the target dataset and the source agent", name));
  // The files must be of the tasks the models and the source data are of: a target dataset or
  // an agent of another task was read with the wrong widths (heap corruption).
  if (const std::string d = in.target->task.difference(in.models.task()); !d.empty())
    throw InputError(fmt::format("objective '{}': the target dataset is not of the models' task ({}, dataset vs models)", name, d));
  if (const std::string d = in.transfer->source_task().difference(in.source.task); !d.empty())
    throw InputError(fmt::format("objective '{}': the source agent is not of the source dataset's task ({}, agent vs dataset)", name, d));
  if (const std::string d = in.transfer->target_task().difference(in.models.task()); !d.empty())
    throw InputError(fmt::format("objective '{}': the transfer is made for another target task ({}, transfer vs models)", name, d));
  const MappingSpace space = MappingSpace::between(in.source.task, in.models.task());
  std::shared_ptr<const TransferredValues> transfer = in.transfer;
  MappingValues values = [transfer](const IntertaskMapping& m) { return transfer->values(m); };
  std::unique_ptr<MappingObjective> objective;
  if (name == "transferred-value") {
    const double gamma = learning_defaults(in.models.task()).sarsa.gamma;
    objective = std::make_unique<TransferredValueScore>(space, *in.target, values, gamma, settings.value_tuples, settings.seed);
  } else {
    objective = std::make_unique<ModelRolloutScore>(space, rollout_task(*in.target, settings.rollout_starts, settings.rollout_horizon, settings.seed),
                                                    bank_step_model(in.models), values);
  }
  objective->set_threads(settings.threads);
  return objective;
}

}  // namespace game
