#pragma once
// The target's transition bank as a StepModel (model_rollout_score.h): each row's next state is
// the bank's prediction under that row's action. The bank must outlive the model.

#include "models/transition_bank.h"
#include "objectives/model_rollout_score.h"

namespace game {

StepModel bank_step_model(const TransitionBank& bank);

}  // namespace game
