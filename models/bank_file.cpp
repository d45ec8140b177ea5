#include "models/bank_file.h"

#include <cstring>
#include <sstream>

#include <caffe2/serialize/inline_container.h>
#include <ATen/CPUGeneratorImpl.h>
#include <torch/script.h>
#include <torch/torch.h>

#include <fmt/format.h>

#include "rl/task_json.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/json_integer.h"
#include "util/json_text.h"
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

// The archive our exporter writes for `bank`: its parameters and output rows, forward() as
// TorchScript, and meta.json and report.json as extra files.
std::string bundle_archive(const TransitionBank& bank, const nlohmann::json& report) {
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
  std::ostringstream out;
  module.save(out, extra);
  return out.str();
}

// The float parameters of `count` networks of `architecture`.
long double parameter_count(const Architecture& architecture, std::size_t count) {
  long double per_network = 0, in = architecture.inputs;
  for (int width : architecture.hidden) {
    per_network += (in + 1) * width;
    in = width;
  }
  return (per_network + in + 1) * static_cast<long double>(count);
}

// The networks meta.json describes, every parameter zero: what the archive must hold, its
// parameters' values aside. Their size is checked against the file's before any is allocated.
TransitionBank described_bank(const nlohmann::json& meta, std::size_t file_bytes, const std::string& path) {
  const TaskSpec task = task_from_file_meta(meta, "game.transition_bank", kBankFormatVersion, path);
  const int m = task.num_state_variables();
  std::vector<BankGroup> groups;
  long double described_bytes = 0;
  for (const auto& gm : meta.at("groups")) {
    const Architecture architecture{m, json_integers<int>(gm.at("hidden"), "a hidden layer width", 1, 4096),
                                    parse_activation(gm.at("activation").get<std::string>())};
    described_bytes += sizeof(float) * parameter_count(architecture, gm.at("outputs").size());
    if (described_bytes > static_cast<long double>(file_bytes))
      throw IoError(fmt::format("{}: bad meta.json: its networks need more bytes of parameters than the file's {} (edited or truncated)", path, file_bytes));
    BankGroup group{{}, {}};
    for (const auto& pair : gm.at("outputs")) {
      if (!pair.is_array() || pair.size() != 2) throw IoError(fmt::format("{}: bad meta.json: an output is not an [action, variable] pair", path));
      const int action = json_integer<int>(pair.at(0), "an output's action"), variable = json_integer<int>(pair.at(1), "an output's variable");
      if (action < 0 || action >= task.num_actions() || variable < 0 || variable >= m)
        throw IoError(fmt::format("{}: bad meta.json: output [{}, {}] names no (action, variable) of {}", path, action, variable, task.name));
      group.outputs.push_back(action * m + variable);
    }
    group.networks = StackedMlp(architecture, static_cast<std::int64_t>(group.outputs.size()));
    groups.push_back(std::move(group));
  }
  return TransitionBank(task, std::move(groups), path);
}

bool is_extra_file(const std::string& name) { return name.find("/extra/") != std::string::npos; }
bool is_tensor_data(const std::string& name) { return name.find("/data/") != std::string::npos; }

// An archive's records as LibTorch's own zip reader gives them (inflated where LibTorch
// compressed them, as it does the code): reading a record runs nothing.
class ArchiveRecords {
 public:
  explicit ArchiveRecords(const std::string& bytes) : stream_(bytes), reader_(&stream_) {}
  std::string record(const std::string& entry_name) {
    const std::string name = entry_name.substr(entry_name.find('/') + 1);  // the reader names records below the archive's folder
    auto [data, size] = reader_.getRecord(name);
    return std::string(static_cast<const char*>(data.get()), size);
  }

 private:
  std::istringstream stream_;
  caffe2::serialize::PyTorchStreamReader reader_;
};

// Every entry of the archive (`bytes`) is the one our exporter writes for the networks that
// meta.json describes (`expected`): the same names in the same order; the TorchScript code, its
// debug records, constants and pickled structure the same bytes (once inflated); each tensor's
// storage stored, of the same size; meta.json and report.json stored (they are read as JSON).
// Only then may LibTorch load it: its code is then ours, never the file's, and nothing of the
// file runs.
void check_exporter_structure(const std::string& bytes, const std::vector<ZipEntry>& entries, const std::string& expected, const std::string& path) {
  const std::vector<ZipEntry> ours = check_zip_structure(expected, "the exporter's own archive");
  auto refuse = [&](const std::string& what) {
    throw IoError(fmt::format("{}: {}, not what GAME's exporter writes for the networks its meta.json describes (edited, or not a GAME "
                              "bundle); refused before any of it is loaded",
                              path, what));
  };
  if (entries.size() != ours.size()) refuse(fmt::format("{} archive entries where the exporter writes {}", entries.size(), ours.size()));
  // The archive's folder is named after the file it was first saved as; what lies below it is
  // the exporter's.
  auto below_folder = [](const std::string& name) { return name.substr(name.find('/') + 1); };
  const std::string folder = entries.empty() ? "" : entries[0].name.substr(0, entries[0].name.find('/') + 1);
  std::vector<std::size_t> to_compare;
  for (std::size_t k = 0; k < ours.size(); ++k) {
    const ZipEntry &found = entries[k], &own = ours[k];
    if (found.name.rfind(folder, 0) != 0 || below_folder(found.name) != below_folder(own.name))
      refuse(fmt::format("entry {} is '{}' where the exporter writes '{}{}'", k, found.name, folder, below_folder(own.name)));
    const bool stored = found.method == 0 && found.size == found.uncompressed_size;
    if (is_extra_file(own.name) || is_tensor_data(own.name)) {
      if (!stored) refuse(fmt::format("entry '{}' is compressed", found.name));
      if (is_tensor_data(own.name) && found.size != own.size)
        refuse(fmt::format("tensor storage '{}' holds {} bytes where its networks have {}", found.name, found.size, own.size));
      continue;
    }
    // Sizes first: an inflated record is allocated at its declared size.
    if ((found.method != 0 && found.method != 8) || found.uncompressed_size != own.uncompressed_size)
      refuse(fmt::format("entry '{}' is not the exporter's (its size or compression differs)", found.name));
    to_compare.push_back(k);
  }
  try {
    ArchiveRecords theirs(bytes), mine(expected);
    for (std::size_t k : to_compare)
      if (theirs.record(entries[k].name) != mine.record(ours[k].name)) refuse(fmt::format("entry '{}' differs", entries[k].name));
  } catch (const c10::Error&) {
    refuse("an entry that cannot be read (its compressed data is broken)");
  }
}

// Each group's output rows in the module's buffer are meta.json's, and every parameter and prediction is finite.
void check_loaded_values(const TransitionBank& bank, torch::jit::Module& module, const std::string& path) {
  for (std::size_t g = 0; g < bank.groups().size(); ++g) {
    const torch::Tensor stored = module.attr(fmt::format("g{}_outputs", g)).toTensor();
    const std::vector<int>& described = bank.groups()[g].outputs;
    bool same = stored.numel() == static_cast<std::int64_t>(described.size());
    for (std::size_t k = 0; same && k < described.size(); ++k) same = stored[static_cast<std::int64_t>(k)].item<std::int64_t>() == described[k];
    if (!same) throw IoError(fmt::format("{}: meta.json's outputs of group {} are not the networks' in the module (edited?)", path, g));
    if (!torch::isfinite(bank.groups()[g].networks.flat()).all().item<bool>())
      throw IoError(fmt::format("{}: group {} ({}) has a parameter that is NaN or infinite", path, g, bank.groups()[g].networks.architecture().name()));
  }
  // Finite weights can still overflow (3e38 everywhere): every network must give finite
  // predictions on states in and around the task's bounds (scaled [-1, 2]), with our own code.
  torch::NoGradGuard no_grad;
  const torch::Tensor probe = torch::rand({256, bank.num_state_variables()}, torch::make_generator<at::CPUGeneratorImpl>(7)) * 3 - 1;
  const torch::Tensor finite = torch::isfinite(bank.predict_by_network(probe)).all(1);
  for (std::int64_t k = 0; k < finite.size(0); ++k)
    if (!finite[k].item<bool>())
      throw IoError(fmt::format("{}: network ({}, {}) predicts non-finite values for states in its task's bounds (weights too large?)", path,
                                bank.task().actions[static_cast<std::size_t>(k / bank.num_state_variables())],
                                bank.task().state_variables[static_cast<std::size_t>(k % bank.num_state_variables())].name));
}

}  // namespace

void save_bank(const std::string& path, const TransitionBank& bank, const nlohmann::json& report) {
  write_file_atomically(path, bundle_archive(bank, report), /*binary=*/true);
}

LoadedBank load_bank(const std::string& path) {
  const std::string bytes = read_file(path);
  // Our own zip reader first: LibTorch's (miniz) overruns on some malformed archives.
  const std::vector<ZipEntry> entries = check_zip_structure(bytes, path);
  auto entry_named = [&](const char* suffix) -> const ZipEntry* {
    for (const ZipEntry& e : entries)
      if (e.name.size() > std::strlen(suffix) && e.name.compare(e.name.size() - std::strlen(suffix), std::string::npos, suffix) == 0) return &e;
    return nullptr;
  };
  const ZipEntry* meta_entry = entry_named("/extra/meta.json");
  if (!meta_entry || meta_entry->method != 0) throw IoError(fmt::format("{}: no meta.json inside: not a GAME models bundle", path));
  LoadedBank loaded;
  try {
    const nlohmann::json meta = parse_json(std::string(entry_bytes(bytes, *meta_entry)), path + "'s meta.json");
    const TransitionBank described = described_bank(meta, bytes.size(), path);
    check_exporter_structure(bytes, entries, bundle_archive(described, nlohmann::json::object()), path);
    const ZipEntry* report_entry = entry_named("/extra/report.json");
    loaded.report = report_entry && report_entry->size > 0 ? parse_json(std::string(entry_bytes(bytes, *report_entry)), path + "'s report.json")
                                                           : nlohmann::json::object();
    torch::jit::Module module;
    try {
      std::istringstream archive(bytes);  // the bytes just checked, not a second read of the file
      module = torch::jit::load(archive);
    } catch (const std::exception&) {
      throw IoError(fmt::format("{}: not a readable TorchScript archive (truncated?)", path));
    }
    std::vector<BankGroup> groups;
    for (std::size_t g = 0; g < described.groups().size(); ++g) {
      const BankGroup& shape = described.groups()[g];
      std::vector<torch::Tensor> weights, biases;
      for (int l = 0; l < shape.networks.layers(); ++l) {
        weights.push_back(module.attr(fmt::format("g{}_w{}", g, l)).toTensor().detach());
        biases.push_back(module.attr(fmt::format("g{}_b{}", g, l)).toTensor().detach());
      }
      groups.push_back({StackedMlp(shape.networks.architecture(), weights, biases, path), shape.outputs});
    }
    loaded.bank = TransitionBank(described.task(), std::move(groups), path);
    check_loaded_values(loaded.bank, module, path);
  } catch (const nlohmann::json::exception& e) {
    throw IoError(fmt::format("{}: bad meta.json: {}", path, e.what()));
  } catch (const InputError& e) {
    // parse_json's messages name their origin (meta.json or report.json) already.
    const std::string what = e.what();
    throw IoError(what.rfind(path, 0) == 0 ? what : fmt::format("{}: bad meta.json: {}", path, what));
  }
  return loaded;
}

}  // namespace game
