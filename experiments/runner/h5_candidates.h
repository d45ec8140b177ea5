#pragma once
// The H5 study's candidate mappings (h5_config.h says which): the hand-coded mapping, each
// searcher's best, MAP-Elites' elites (at most 10, fittest first) when it ran, and either the
// fitness-stratified sample of every state mapping (Mountain Car: the whole space is small) or
// one-gene perturbations of the hand-coded mapping and random mappings (Keepaway). A mapping
// found twice is one candidate, its origins listed in found_by; names are folder names
// ("hand-coded", "best-game", "s07-r1", "perturb-state-min_dist_K3_T" from min_dist(K3,T), "random-03").
// Every candidate carries its paper fitness.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "experiments/runner/h5_config.h"
#include "experiments/runner/transfer_domain.h"

namespace game {

// Throws InputError when the stratified strategy is asked of a space too big to enumerate.
// `searched`: (objective, the best mapping of its search), added after the searchers' bests as
// "searched-OBJECTIVE", found by "search:OBJECTIVE".
std::vector<TransferAgent> h5_candidates(const ExperimentData& data, const IntertaskMapping& hand_coded,
                                         const std::vector<std::pair<std::string, IntertaskMapping>>& searched, const H5Config& config,
                                         std::uint64_t seed);

}  // namespace game
