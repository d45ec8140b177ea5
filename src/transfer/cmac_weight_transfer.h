#pragma once
// Transfer by CMAC weight initialisation (Taylor, Stone & Liu 2007, Keepaway): the target
// agent starts from weights read through the intertask mapping and then learns as usual.
// Both agents tile each state variable on its own (PerVariableTileCoder) with the same number
// of tilings. Target weight (a, j, tiling t, tile c) takes the source weight
// (action[a], state[j], tiling t, the tile that holds the centre of c's scaled interval), so
// the target's value of a state is the sum of the source's per-variable contributions at the
// mapped variables: Q_t(s, a) = sum_j q_src(state[j], s_j, action[a]). Where source and target
// variables have the same bounds and tile counts, tiles correspond one to one.
// `scale` multiplies every transferred weight (1 = the paper's copy). The source's values are
// in its own units of time kept, summed over its variables: 3v2 keepers trained for 30 hours
// value states at several times what 4v3 learners see early on, and the 4v3 sum runs over 19
// variables, not 13. Measured (3v2 shared keepers of 30 h -> 4v3, 5 h of learning, 3 seeds):
// scale 1 gives a jump start (6.6 s over the first 100 episodes against 3.7-5.6 s from zero)
// but 6.1-6.6 s after 5 h, where learning from zero reaches 8.5-9.2 s; scale 0.2 keeps the
// jump start (7.3-7.6 s) and ends level (8.5-9.0 s).

#include <memory>
#include <vector>

#include "mapping/intertask_mapping.h"
#include "rl/sarsa_lambda.h"

namespace game {

// Overwrites `target`'s weights. Throws InputError if a coder is not per-variable, the tilings
// differ, or the mapping does not fit the agents' variables and actions.
void transfer_cmac_weights(const SarsaLambda& source, const IntertaskMapping& mapping, SarsaLambda& target, double scale = 1.0);

// For teams of keepers: target keeper k starts from source keeper min(k, S - 1) (S source
// weight sets); a single target set (shared weights) takes the first source set.
void transfer_cmac_weights(const std::vector<const SarsaLambda*>& sources, const IntertaskMapping& mapping, const std::vector<SarsaLambda*>& targets,
                           double scale = 1.0);

}  // namespace game
