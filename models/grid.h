#pragma once
// The hyper-parameter grid of the transition networks. The default is the authors' grid
// (shared/ANCHORS.md): hidden (8), (10), (20), (8,8), (10,10); logistic, tanh, relu; Adam
// learning rates 0.001, 0.01, 0.1, 0.2; minibatches of 200 as scikit-learn's MLPRegressor.
// Epochs are a grid axis too, read as checkpoints of one training run: a network trained for
// the largest count is scored on its validation fold after each listed count, so the axis
// costs no extra training.
//
// A grid file is JSON with any of the keys below; an unknown key, a wrong type or an
// out-of-range value is refused with the file, the key and the value named.
//   {"hidden_layers": [[8], [10], [20], [8, 8], [10, 10]], "activations": ["logistic", "tanh", "relu"],
//    "learning_rates": [0.001, 0.01, 0.1, 0.2], "epochs": [10, 30, 60], "batch_size": 200,
//    "max_tuples_per_action": 10000, "refit_restarts": 3}

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "models/activation.h"

namespace game {

struct GridSpec {
  std::vector<std::vector<int>> hidden_layers{{8}, {10}, {20}, {8, 8}, {10, 10}};
  std::vector<Activation> activations{Activation::Logistic, Activation::Tanh, Activation::Relu};
  std::vector<double> learning_rates{0.001, 0.01, 0.1, 0.2};
  std::vector<int> epochs{10, 30, 60};  // ascending
  int batch_size = 200;
  // Training tuples per action kept (a seeded random subset) before the split; 0 = all.
  long max_tuples_per_action = 10000;
  // Initialisations tried when refitting the chosen setting; the lowest training MSE is kept.
  int refit_restarts = 3;

  void validate(const std::string& origin) const;
  std::size_t settings() const { return hidden_layers.size() * activations.size() * learning_rates.size() * epochs.size(); }
};

// Starts from the defaults and overrides the keys present. Throws InputError naming `origin`.
GridSpec grid_from_json(const nlohmann::json& j, const std::string& origin);
GridSpec load_grid(const std::string& path);
nlohmann::json grid_to_json(const GridSpec& grid);

}  // namespace game
