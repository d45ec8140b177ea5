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
// Inference only (no autograd), overwriting x. tanh is computed as 2 sigmoid(2x) - 1: within
// 2e-7 of torch::tanh and about 2.7x faster in this LibTorch build (1.6M floats, one thread:
// 2.3 ms against 6.2 ms), which matters because the fitness is bound by the hidden activations.
void apply_activation_(Activation activation, torch::Tensor& x);
// The TorchScript function that computes it ("torch.sigmoid", ...).
const char* activation_torchscript(Activation activation);

}  // namespace game
