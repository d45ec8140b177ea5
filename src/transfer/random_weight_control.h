#pragma once
// The paper's control for CMAC weight transfer (Keepaway): the target keepers start from
// weights drawn at random from the source agent's, so they get the source's values without the
// structure a mapping carries. Every target weight is one of the source weights, drawn
// uniformly with replacement from all of the source weight sets; `scale` multiplies it as
// transfer_cmac_weights' does.

#include <cstdint>
#include <vector>

#include "rl/sarsa_lambda.h"

namespace game {

// Overwrites every target's weights. Throws InputError when there is no source weight.
void sample_source_weights(const std::vector<const SarsaLambda*>& sources, const std::vector<SarsaLambda*>& targets, std::uint64_t seed,
                           double scale = 1.0);

}  // namespace game
