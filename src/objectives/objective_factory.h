#pragma once
// The offline scores of a mapping by name, each behind the searchers' interface
// (search/mapping_fitness.h), higher is better:
//   fitness            the paper's: 1 - MSE of the target networks on mapped D_source (mapped_fitness.h)
//   discriminative     this project's: whether mapped tuples single out their own target action
//                      (discriminative_fitness.h)
//   transferred-value  minus the Bellman residual of the transferred values on D_target
//                      (transferred_value_score.h)
//   model-rollout      the transferred greedy policy's return inside the transition bank
//                      (model_rollout_score.h, rollout_task.h)
// The last two need D_target and the source agent's transferred values.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "data/transition_dataset.h"
#include "models/transition_bank.h"
#include "search/mapping_fitness.h"
#include "transfer/transferred_values.h"

namespace game {

// The largest counts a config or flag may ask for (the H5 study's config and `game evolve`).
constexpr long kMaxValueTuples = 100'000'000;
constexpr long kMaxRolloutStarts = 1'000'000;

struct ObjectiveSettings {
  std::size_t value_tuples = 5000;  // transferred-value: D_target rows used
  std::size_t rollout_starts = 50;  // model-rollout: start states
  int rollout_horizon = 1000;       // model-rollout: steps per rollout
  std::uint64_t seed = 1;           // samples of D_target rows, the termination fit
  int threads = 1;                  // fitness_batch's
};

struct ObjectiveInputs {
  const TransitionBank& models;
  const TransitionDataset& source;
  const TransitionDataset* target = nullptr;          // D_target
  std::shared_ptr<const TransferredValues> transfer;  // the source agent through the domain's method
};

// The paper's offline fitness: the default objective, and the first of objective_names().
inline constexpr const char* kPaperFitness = "fitness";
const std::vector<std::string>& objective_names();  // kPaperFitness first
// Whether the objective judges the transferred values (ObjectiveInputs::target and transfer).
bool objective_needs_transfer(const std::string& name);
// Throws InputError for an unknown name (listing the names) or a missing input.
std::unique_ptr<MappingFitness> make_objective(const std::string& name, const ObjectiveInputs& inputs, const ObjectiveSettings& settings);

}  // namespace game
