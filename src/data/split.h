#pragma once
// Seeded train/test split and k-fold cross-validation folds, stratified by action: the
// networks of action a learn from the tuples with action a, so each action's tuples are split
// on their own (every action gets its share of test tuples and of every fold).

#include <cstdint>
#include <vector>

#include "data/transition_dataset.h"

namespace game {

using RowIndices = std::vector<std::int64_t>;

struct ActionSplit {
  // [action] -> rows of the dataset
  std::vector<RowIndices> train;
  std::vector<RowIndices> test;
  // [action][fold] -> rows of train[action] held out in that fold (disjoint, covering train)
  std::vector<std::vector<RowIndices>> folds;

  // The rows of train[action] outside fold f: what that fold trains on.
  RowIndices fold_training_rows(int action, int fold) const;
};

// Each action's rows are shuffled (Fisher-Yates, our Rng) and the first
// round(test_fraction * n) become test rows; the rest are dealt into `folds` folds of sizes
// differing by at most one. With max_per_action > 0, each action keeps only that many of its
// shuffled rows first (a seeded subsample). Throws InputError for a fraction outside [0, 1)
// or folds < 2 (folds == 0 skips cross-validation), and names the action with too few tuples.
ActionSplit split_by_action(const TransitionDataset& data, double test_fraction, int folds, std::uint64_t seed, long max_per_action = 0);

}  // namespace game
