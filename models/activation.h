#pragma once
// Hidden-layer activations of the transition networks, with the names scikit-learn's
// MLPRegressor uses (the authors' grid: logistic, tanh, relu).

#include <string>

#include <torch/types.h>

namespace game {

enum class Activation { Logistic, Tanh, Relu };

const char* activation_name(Activation activation);
// Throws InputError naming the value for anything but logistic, tanh, relu.
Activation parse_activation(const std::string& name);
torch::Tensor apply_activation(Activation activation, const torch::Tensor& x);
// The TorchScript function that computes it ("torch.sigmoid", ...).
const char* activation_torchscript(Activation activation);

}  // namespace game
