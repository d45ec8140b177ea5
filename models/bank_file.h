#pragma once
// The models bundle: one TorchScript module that torch.jit.load opens in C++ and in Python,
//   forward(states: Tensor[B, m]) -> Tensor[v, B, m]
// (scaled states in, every network's scaled prediction out, in action order), with the
// parameters of group g as g{g}_w{l} [K, in, out] and g{g}_b{l} [K, 1, out], its output rows as
// the buffer g{g}_outputs, and two extra files in the archive:
//   meta.json:   {"format": "game.transition_bank", "version": 1, "env", "state_variables",
//                 "actions", "groups": [{"hidden", "activation", "outputs": [[action, variable]...]}]}
//   report.json: the training report (grid, chosen settings, CV and test MSE per network).

#include <string>

#include <nlohmann/json.hpp>

#include "models/transition_bank.h"

namespace game {

inline constexpr int kBankFormatVersion = 1;

struct LoadedBank {
  TransitionBank bank;
  nlohmann::json report;
};

// Written to a temporary name, then renamed.
void save_bank(const std::string& path, const TransitionBank& bank, const nlohmann::json& report);
// Throws IoError naming the file and what is wrong.
LoadedBank load_bank(const std::string& path);

}  // namespace game
