#include "models/bank_file.h"

#include <fstream>
#include <sstream>

#include <torch/script.h>
#include <ATen/CPUGeneratorImpl.h>
#include <torch/torch.h>

#include <fmt/format.h>

#include "rl/task_json.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/zip_structure.h"

namespace game {

namespace {

// TorchScript source of forward(): per chunk of samples, each group's stacked MLP, written
// into its output rows.
std::string forward_source(const TransitionBank& bank) {
  const int v = bank.num_actions(), m = bank.num_state_variables();
  std::ostringstream s;
  s << "def forward(self, states: Tensor) -> Tensor:\n"
    << "    n = states.size(0)\n"
    << "    out = torch.zeros([" << v * m << ", n], dtype=states.dtype)\n"
    << "    for start in range(0, n, " << TransitionBank::kChunk << "):\n"
    << "        x = states[start:start + " << TransitionBank::kChunk << "]\n"
    << "        c = x.size(0)\n";
  for (std::size_t g = 0; g < bank.groups().size(); ++g) {
    const StackedMlp& net = bank.groups()[g].networks;
    s << "        h = x.unsqueeze(0).expand(" << net.count() << ", c, " << m << ")\n";
    for (int l = 0; l < net.layers(); ++l) {
      s << "        h = torch.baddbmm(self.g" << g << "_b" << l << ", h, self.g" << g << "_w" << l << ")\n";
      if (l + 1 < net.layers()) s << "        h = " << activation_torchscript(net.architecture().activation) << "(h)\n";
    }
    s << "        out[:, start:start + c].index_copy_(0, self.g" << g << "_outputs, h.squeeze(2))\n";
  }
  s << "    return out.view([" << v << ", " << m << ", n]).permute([0, 2, 1]).contiguous()\n";
  return s.str();
}

nlohmann::json bank_meta(const TransitionBank& bank) {
  const int m = bank.num_state_variables();
  nlohmann::json meta = file_meta(bank.task(), "game.transition_bank", kBankFormatVersion);
  nlohmann::json groups = nlohmann::json::array();
  for (const auto& group : bank.groups()) {
    nlohmann::json outputs = nlohmann::json::array();
    for (int out : group.outputs) outputs.push_back({out / m, out % m});
    groups.push_back({{"hidden", group.networks.architecture().hidden},
                      {"activation", activation_name(group.networks.architecture().activation)},
                      {"outputs", outputs}});
  }
  meta["groups"] = groups;
  return meta;
}

// meta.json must describe what the TorchScript module itself computes, or a bundle whose
// metadata was edited (an activation changed, two outputs swapped) would load and score
// wrongly: each group's outputs are compared with the module's own buffer, and the whole
// bank's predictions on seeded probe states with the module's forward().
void check_meta_matches_module(const TransitionBank& bank, torch::jit::Module& module, const std::string& path) {
  for (std::size_t g = 0; g < bank.groups().size(); ++g) {
    const torch::Tensor stored = module.attr(fmt::format("g{}_outputs", g)).toTensor();
    const std::vector<int>& described = bank.groups()[g].outputs;
    bool same = stored.numel() == static_cast<std::int64_t>(described.size());
    for (std::size_t k = 0; same && k < described.size(); ++k) same = stored[static_cast<std::int64_t>(k)].item<std::int64_t>() == described[k];
    if (!same) throw IoError(fmt::format("{}: meta.json's outputs of group {} are not the networks' in the module (edited?)", path, g));
  }
  torch::NoGradGuard no_grad;
  const torch::Tensor probe = torch::rand({64, bank.num_state_variables()}, torch::make_generator<at::CPUGeneratorImpl>(7));
  const torch::Tensor own = module.forward({probe}).toTensor(), described = bank.predict(probe);
  if (!own.sizes().equals(described.sizes()) || !torch::allclose(own, described, 1e-4, 1e-5))
    throw IoError(fmt::format("{}: meta.json does not describe the networks in the module (an activation or a layer edited?)", path));
}

}  // namespace

void save_bank(const std::string& path, const TransitionBank& bank, const nlohmann::json& report) {
  torch::jit::Module module("GameTransitionBank");
  module.register_attribute("training", c10::BoolType::get(), false);
  for (std::size_t g = 0; g < bank.groups().size(); ++g) {
    const auto& group = bank.groups()[g];
    for (int l = 0; l < group.networks.layers(); ++l) {
      module.register_parameter(fmt::format("g{}_w{}", g, l), group.networks.weight(l).contiguous().clone(), false);
      module.register_parameter(fmt::format("g{}_b{}", g, l), group.networks.bias(l).contiguous().clone(), false);
    }
    module.register_buffer(fmt::format("g{}_outputs", g),
                           torch::tensor(std::vector<std::int64_t>(group.outputs.begin(), group.outputs.end()), torch::kInt64));
  }
  module.define(forward_source(bank));
  const torch::jit::ExtraFilesMap extra{{"meta.json", bank_meta(bank).dump(2)}, {"report.json", report.dump(2)}};
  write_file_atomically(
      path, [&](std::ostream& out) { module.save(out, extra); }, /*binary=*/true);
}

LoadedBank load_bank(const std::string& path) {
  torch::jit::ExtraFilesMap extra{{"meta.json", ""}, {"report.json", ""}};
  torch::jit::Module module;
  const std::string bytes = read_file(path);
  check_zip_structure(bytes, path);  // before LibTorch's zip reader, which overruns on some malformed archives
  try {
    std::istringstream archive(bytes);  // the bytes just checked, not a second read of the file
    module = torch::jit::load(archive, c10::nullopt, extra);
  } catch (const std::exception&) {
    throw IoError(fmt::format("{}: not a TorchScript archive (truncated, or not a models bundle)", path));
  }
  if (extra["meta.json"].empty()) throw IoError(fmt::format("{}: no meta.json inside: not a GAME models bundle", path));
  LoadedBank loaded;
  try {
    const auto meta = nlohmann::json::parse(extra["meta.json"]);
    const TaskSpec task = task_from_file_meta(meta, "game.transition_bank", kBankFormatVersion, path);
    const int m = task.num_state_variables();
    std::vector<BankGroup> groups;
    for (std::size_t g = 0; g < meta.at("groups").size(); ++g) {
      const auto& gm = meta.at("groups")[g];
      Architecture architecture{m, gm.at("hidden").get<std::vector<int>>(), parse_activation(gm.at("activation").get<std::string>())};
      std::vector<torch::Tensor> weights, biases;
      for (std::size_t l = 0; l <= architecture.hidden.size(); ++l) {
        const auto w_name = fmt::format("g{}_w{}", g, l), b_name = fmt::format("g{}_b{}", g, l);
        if (!module.hasattr(w_name) || !module.hasattr(b_name)) throw IoError(fmt::format("{}: parameter {} is missing", path, w_name));
        weights.push_back(module.attr(w_name).toTensor().detach());
        biases.push_back(module.attr(b_name).toTensor().detach());
      }
      BankGroup group{StackedMlp(architecture, weights, biases, path), {}};
      for (const auto& pair : gm.at("outputs")) group.outputs.push_back(pair.at(0).get<int>() * m + pair.at(1).get<int>());
      groups.push_back(std::move(group));
    }
    loaded.bank = TransitionBank(task, std::move(groups), path);
    check_meta_matches_module(loaded.bank, module, path);
    loaded.report = extra["report.json"].empty() ? nlohmann::json::object() : nlohmann::json::parse(extra["report.json"]);
  } catch (const nlohmann::json::exception& e) {
    throw IoError(fmt::format("{}: bad meta.json: {}", path, e.what()));
  } catch (const InputError& e) {
    throw IoError(fmt::format("{}: bad meta.json: {}", path, e.what()));
  }
  return loaded;
}

}  // namespace game
