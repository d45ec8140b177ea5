#pragma once
// Every seed stream of the project, in one place: derive_seed(seed, stream, index) (random.h)
// gives each stochastic part of a run its own reproducible stream. Changing a value changes
// every result that draws from it; adding a stream needs a value no other stream uses.

#include <cstdint>

namespace game::seed_streams {

// Episodes and agents (the CLI, collection, training, transfer trials).
inline constexpr std::uint64_t kEpisode = 1;        // episode i starts from derive_seed(seed, kEpisode, i)
inline constexpr std::uint64_t kAgent = 2;          // an agent's action selection
inline constexpr std::uint64_t kRandomAction = 3;   // uniformly random actions (collection)
inline constexpr std::uint64_t kRolloutPolicy = 1;  // `game env rollout --policy random` of an MDP task
inline constexpr std::uint64_t kMovementNoise = 1;  // an SMDP episode's movement noise, under its start seed
inline constexpr std::uint64_t kSensorDraws = 2;    // its players' sensors' draws (far objects), under the episode's noise seed

// Datasets and models.
inline constexpr std::uint64_t kSplitShuffle = 10;  // the per-action shuffle of split_by_action
inline constexpr std::uint64_t kEpochOrder = 40;    // minibatch order per epoch (batched fit)
inline constexpr std::uint64_t kSplit = 50;         // the trainer's train/test split
inline constexpr std::uint64_t kFoldOrder = 51;
inline constexpr std::uint64_t kFoldInit = 52;
inline constexpr std::uint64_t kRefitOrder = 53;
inline constexpr std::uint64_t kRefitInit = 54;

// Searches and experiments.
inline constexpr std::uint64_t kSearchTrial = 60;        // search trial t: derive_seed(seed, kSearchTrial, t)
inline constexpr std::uint64_t kIsland = 61;             // island i of an island-model GAME run (search/island_game.h)
inline constexpr std::uint64_t kTargetExploration = 70;  // the experiment's D_target
inline constexpr std::uint64_t kModels = 71;             // the experiment's transition networks
inline constexpr std::uint64_t kSearch = 72;             // the experiment's searches
inline constexpr std::uint64_t kSearchObjective = 73;    // a search's objective other than the fitness (its samples of D_target)
inline constexpr std::uint64_t kTuning = 80;             // transfer agents' tuning seeds
inline constexpr std::uint64_t kRandomWeights = 81;      // the random-weights control of a CMAC transfer trial

// The H5 study (experiments/runner/h5_study.h).
inline constexpr std::uint64_t kH5Candidates = 90;  // perturbed and random candidates
inline constexpr std::uint64_t kH5Scores = 91;      // the scores' samples of D_target, the termination fit
inline constexpr std::uint64_t kH5Bootstrap = 92;   // bootstrap interval i: derive_seed(seed, kH5Bootstrap, i)
inline constexpr std::uint64_t kH5Search = 93;      // the search on the best-predicting objective

}  // namespace game::seed_streams
