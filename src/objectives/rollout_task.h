#pragma once
// What a model rollout (model_rollout_score.h) takes from the target task and D_target:
//   start states: D_target's episode starts (row 0 and every row whose state is not the
//     previous row's next state, or follows a termination); when those are more than a fifth
//     of the rows (per-cycle Keepaway tuples from several keepers' views), a seeded sample of
//     rows instead; at most `max_starts`, spread evenly over the candidates;
//   reward: D_target's mean reward per tuple (Mountain Car's -1; Keepaway's seconds per tuple);
//   termination: declared where the task's family declares it (envs/task_family.h
//     terminal_test; MC3D: x >= 0.5 and y >= 0.5), else learned
//     from D_target: a logistic regression of `terminated` on the scaled next state and its
//     squares, fitted by full-batch gradient descent.

#include <cstdint>

#include "data/transition_dataset.h"
#include "objectives/model_rollout_score.h"

namespace game {

// The task's own termination, or an empty function when it declares none the rollout can use.
TerminationModel declared_termination(const TaskSpec& task);
TerminationModel learned_termination(const TransitionDataset& data, std::uint64_t seed);

RolloutTask rollout_task(const TransitionDataset& target, std::size_t max_starts, int horizon, std::uint64_t seed);

}  // namespace game
