#include "models/activation.h"

#include <torch/torch.h>

#include <fmt/format.h>

#include "util/errors.h"

namespace game {

const char* activation_name(Activation activation) {
  switch (activation) {
    case Activation::Logistic:
      return "logistic";
    case Activation::Tanh:
      return "tanh";
    case Activation::Relu:
      return "relu";
  }
  return "?";
}

Activation parse_activation(const std::string& name) {
  if (name == "logistic") return Activation::Logistic;
  if (name == "tanh") return Activation::Tanh;
  if (name == "relu") return Activation::Relu;
  throw InputError(fmt::format("unknown activation '{}' (known: logistic, tanh, relu)", name));
}

torch::Tensor apply_activation(Activation activation, const torch::Tensor& x) {
  switch (activation) {
    case Activation::Logistic:
      return torch::sigmoid(x);
    case Activation::Tanh:
      return torch::tanh(x);
    case Activation::Relu:
      return torch::relu(x);
  }
  return x;
}

void apply_activation_(Activation activation, torch::Tensor& x) {
  switch (activation) {
    case Activation::Logistic:
      x.sigmoid_();
      return;
    case Activation::Tanh:
      x.mul_(2).sigmoid_().mul_(2).sub_(1);
      return;
    case Activation::Relu:
      x.relu_();
      return;
  }
}

const char* activation_torchscript(Activation activation) {
  switch (activation) {
    case Activation::Logistic:
      return "torch.sigmoid";
    case Activation::Tanh:
      return "torch.tanh";
    case Activation::Relu:
      return "torch.relu";
  }
  return "?";
}

}  // namespace game
