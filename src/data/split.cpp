#include "data/split.h"

#include <cmath>

#include <fmt/format.h>

#include "util/errors.h"
#include "util/random.h"
#include "util/seed_streams.h"

namespace game {

RowIndices ActionSplit::fold_training_rows(int action, int fold) const {
  const auto& held_out = folds[static_cast<std::size_t>(action)];
  RowIndices rows;
  for (std::size_t f = 0; f < held_out.size(); ++f)
    if (static_cast<int>(f) != fold) rows.insert(rows.end(), held_out[f].begin(), held_out[f].end());
  return rows;
}

ActionSplit split_by_action(const TransitionDataset& data, double test_fraction, int folds, std::uint64_t seed, long max_per_action) {
  if (!(test_fraction >= 0 && test_fraction < 1)) throw InputError(fmt::format("test fraction must be in [0, 1), got {}", test_fraction));
  if (folds == 1 || folds < 0) throw InputError(fmt::format("folds must be 0 (no cross-validation) or >= 2, got {}", folds));
  const int actions = data.task.num_actions();
  std::vector<RowIndices> by_action(static_cast<std::size_t>(actions));
  for (std::size_t i = 0; i < data.size(); ++i) by_action[static_cast<std::size_t>(data.actions[i])].push_back(static_cast<std::int64_t>(i));

  ActionSplit split;
  split.train.resize(static_cast<std::size_t>(actions));
  split.test.resize(static_cast<std::size_t>(actions));
  split.folds.resize(static_cast<std::size_t>(actions));
  for (int a = 0; a < actions; ++a) {
    RowIndices& rows = by_action[static_cast<std::size_t>(a)];
    Rng rng(derive_seed(seed, seed_streams::kSplitShuffle, static_cast<std::uint64_t>(a)));
    for (std::size_t i = rows.size(); i > 1; --i) std::swap(rows[i - 1], rows[rng.below(i)]);
    if (max_per_action > 0 && rows.size() > static_cast<std::size_t>(max_per_action)) rows.resize(static_cast<std::size_t>(max_per_action));
    const auto n_test = static_cast<std::size_t>(std::lround(test_fraction * static_cast<double>(rows.size())));
    const std::size_t minimum = static_cast<std::size_t>(std::max(folds, 1)) + (test_fraction > 0 ? 1 : 0);
    if (rows.size() - n_test < static_cast<std::size_t>(std::max(folds, 1)) || rows.size() < minimum)
      throw InputError(fmt::format("action '{}' has {} tuples: too few for a {:.0f}% test split and {} folds",
                                   data.task.actions[static_cast<std::size_t>(a)], rows.size(), 100 * test_fraction, folds));
    split.test[static_cast<std::size_t>(a)].assign(rows.begin(), rows.begin() + static_cast<std::ptrdiff_t>(n_test));
    RowIndices& train = split.train[static_cast<std::size_t>(a)];
    train.assign(rows.begin() + static_cast<std::ptrdiff_t>(n_test), rows.end());
    auto& action_folds = split.folds[static_cast<std::size_t>(a)];
    action_folds.resize(static_cast<std::size_t>(folds));
    for (std::size_t i = 0; i < train.size() && folds > 0; ++i) action_folds[i % static_cast<std::size_t>(folds)].push_back(train[i]);
  }
  return split;
}

}  // namespace game
