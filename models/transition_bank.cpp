#include "models/transition_bank.h"

#include <torch/torch.h>

#include <fmt/format.h>

#include "util/errors.h"

namespace game {

TransitionBank::TransitionBank(TaskSpec task, std::vector<BankGroup> groups, const std::string& origin)
    : task_(std::move(task)), groups_(std::move(groups)) {
  const int v = task_.num_actions(), m = task_.num_state_variables();
  location_.assign(static_cast<std::size_t>(v * m), {-1, -1});
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    const auto& group = groups_[g];
    if (group.networks.architecture().inputs != m)
      throw IoError(fmt::format("{}: group {} takes {} inputs, the task has {} state variables", origin, g, group.networks.architecture().inputs, m));
    if (static_cast<std::int64_t>(group.outputs.size()) != group.networks.count())
      throw IoError(fmt::format("{}: group {} has {} networks but {} outputs", origin, g, group.networks.count(), group.outputs.size()));
    for (std::size_t k = 0; k < group.outputs.size(); ++k) {
      const int out = group.outputs[k];
      if (out < 0 || out >= v * m) throw IoError(fmt::format("{}: group {} output {} is out of range 0..{}", origin, g, out, v * m - 1));
      if (location_[static_cast<std::size_t>(out)].first >= 0)
        throw IoError(fmt::format("{}: network ({}, {}) appears twice", origin, task_.actions[static_cast<std::size_t>(out / m)],
                                  task_.state_variables[static_cast<std::size_t>(out % m)].name));
      location_[static_cast<std::size_t>(out)] = {static_cast<int>(g), static_cast<int>(k)};
    }
    output_index_.push_back(torch::tensor(std::vector<std::int64_t>(group.outputs.begin(), group.outputs.end()), torch::kInt64));
  }
  for (int out = 0; out < v * m; ++out)
    if (location_[static_cast<std::size_t>(out)].first < 0)
      throw IoError(fmt::format("{}: no network for action '{}', variable '{}'", origin, task_.actions[static_cast<std::size_t>(out / m)],
                                task_.state_variables[static_cast<std::size_t>(out % m)].name));
  action_slices_.resize(static_cast<std::size_t>(v));
  for (int a = 0; a < v; ++a)
    for (std::size_t g = 0; g < groups_.size(); ++g) {
      std::vector<std::int64_t> rows, variables;
      for (std::size_t k = 0; k < groups_[g].outputs.size(); ++k)
        if (groups_[g].outputs[k] / m == a) {
          rows.push_back(static_cast<std::int64_t>(k));
          variables.push_back(groups_[g].outputs[k] % m);
        }
      if (!rows.empty())
        action_slices_[static_cast<std::size_t>(a)].push_back({groups_[g].networks.select(torch::tensor(rows)), torch::tensor(variables)});
    }
}

torch::Tensor TransitionBank::predict_action(int action, const torch::Tensor& states) const {
  torch::NoGradGuard no_grad;
  const std::int64_t n = states.size(0);
  torch::Tensor out = torch::empty({num_state_variables(), n}, torch::kFloat32);
  for (std::int64_t start = 0; start < n; start += kChunk) {
    const std::int64_t count = std::min(kChunk, n - start);
    const torch::Tensor x = states.narrow(0, start, count);
    torch::Tensor slice = out.narrow(1, start, count);
    for (const auto& part : action_slices_.at(static_cast<std::size_t>(action)))
      slice.index_copy_(0, part.variables, part.networks.forward_shared(x));
  }
  return out;
}

std::pair<int, int> TransitionBank::locate(int action, int variable) const {
  return location_.at(static_cast<std::size_t>(action * num_state_variables() + variable));
}

torch::Tensor TransitionBank::predict(const torch::Tensor& states) const {
  const int v = num_actions(), m = num_state_variables();
  return predict_by_network(states).view({v, m, states.size(0)}).permute({0, 2, 1}).contiguous();
}

torch::Tensor TransitionBank::predict_by_network(const torch::Tensor& states) const {
  torch::NoGradGuard no_grad;
  const int v = num_actions(), m = num_state_variables();
  const std::int64_t n = states.size(0);
  torch::Tensor out = torch::empty({v * m, n}, torch::kFloat32);
  for (std::int64_t start = 0; start < n; start += kChunk) {
    const std::int64_t count = std::min(kChunk, n - start);
    const torch::Tensor x = states.narrow(0, start, count);
    torch::Tensor slice = out.narrow(1, start, count);
    for (std::size_t g = 0; g < groups_.size(); ++g) slice.index_copy_(0, output_index_[g], groups_[g].networks.forward_shared(x));
  }
  return out;
}

}  // namespace game
