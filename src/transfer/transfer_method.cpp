#include "transfer/transfer_method.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "rl/learning_defaults.h"
#include "rl/tile_coder.h"
#include "transfer/blended_q_value_reuse.h"
#include "transfer/cmac_weight_transfer.h"
#include "transfer/q_value_reuse.h"
#include "transfer/random_weight_control.h"
#include "util/errors.h"
#include "util/json_text.h"
#include "util/random.h"
#include "util/seed_streams.h"

namespace game {

void PriorStart::apply(const std::vector<SarsaLambda*>& targets, std::uint64_t) const {
  if (prior_)
    for (SarsaLambda* target : targets) target->set_prior(prior_);
}

QPrior TransferMethod::values(std::shared_ptr<const LoadedAgent> source, const TaskSpec& target_task, const IntertaskMapping& mapping) const {
  const std::shared_ptr<const TargetStart> start = prepare(std::move(source), target_task, uses_mapping() ? &mapping : nullptr);
  const LearningDefaults d = learning_defaults(target_task);
  auto target =
      std::make_shared<SarsaLambda>(std::shared_ptr<const TileCoder>(make_tile_coder(d.tile_coding)), target_task.num_actions(), d.sarsa, 0);
  start->apply({target.get()}, 0);
  return [target = std::shared_ptr<const SarsaLambda>(std::move(target))](const double* scaled, double* out) { target->q_values(scaled, out); };
}

namespace {

void refuse_unknown_keys(const nlohmann::json& settings, const std::string& method, const std::vector<std::string>& known) {
  if (!settings.is_object()) throw InputError(fmt::format("{} settings must be a JSON object, got {}", method, brief_json(settings)));
  for (const auto& [key, value] : settings.items())
    if (std::find(known.begin(), known.end(), key) == known.end())
      throw InputError(known.empty() ? fmt::format("{} settings: unknown key '{}' (it takes no settings)", method, key)
                                     : fmt::format("{} settings: unknown key '{}' (known: {})", method, key, fmt::join(known, ", ")));
}

// The source's first weight set, sharing the source's lifetime (an aliasing pointer).
std::shared_ptr<const SarsaLambda> first_set(const std::shared_ptr<const LoadedAgent>& source) {
  return std::shared_ptr<const SarsaLambda>(source, source->agent.get());
}

class NoTransfer final : public TransferMethod {
 public:
  bool uses_mapping() const override { return false; }
  std::shared_ptr<const TargetStart> prepare(std::shared_ptr<const LoadedAgent>, const TaskSpec&, const IntertaskMapping*) const override {
    return std::make_shared<const PriorStart>(QPrior{});
  }
};

class QValueReuseMethod final : public TransferMethod {
 public:
  std::shared_ptr<const TargetStart> prepare(std::shared_ptr<const LoadedAgent> source, const TaskSpec& target_task,
                                             const IntertaskMapping* mapping) const override {
    return std::make_shared<const PriorStart>(values(std::move(source), target_task, *mapping));
  }
  // The reused values themselves: the target agent's own weights start at zero.
  QPrior values(std::shared_ptr<const LoadedAgent> source, const TaskSpec& target_task, const IntertaskMapping& mapping) const override {
    const TaskSpec& source_task = source->info.task;
    return QValueReuse::as_prior(std::make_shared<const QValueReuse>(first_set(source), source_task, target_task, mapping));
  }
};

class MasterBlendMethod final : public TransferMethod {
 public:
  explicit MasterBlendMethod(std::vector<std::vector<double>> blend) : blend_(std::move(blend)) {}
  std::shared_ptr<const TargetStart> prepare(std::shared_ptr<const LoadedAgent> source, const TaskSpec& target_task,
                                             const IntertaskMapping* mapping) const override {
    return std::make_shared<const PriorStart>(values(std::move(source), target_task, *mapping));
  }
  // The blend of the mapping's state genes; its action genes play no part.
  QPrior values(std::shared_ptr<const LoadedAgent> source, const TaskSpec& target_task, const IntertaskMapping& mapping) const override {
    const TaskSpec& source_task = source->info.task;
    return BlendedQValueReuse::as_prior(std::make_shared<const BlendedQValueReuse>(first_set(source), source_task, target_task, mapping.state, blend_));
  }

 private:
  std::vector<std::vector<double>> blend_;
};

// The CMAC methods' settings: the rule of cmac_weight_transfer.h and the weights' factor.
struct CmacSettings {
  CmacTransferRule rule = CmacTransferRule::Jmlr2007;
  double scale = 1.0;

  static CmacSettings from_json(const nlohmann::json& settings, const std::string& method) {
    refuse_unknown_keys(settings, method, {"cmac_transfer", "weight_scale"});
    CmacSettings s;
    try {
      if (settings.contains("cmac_transfer")) s.rule = parse_cmac_transfer(settings.at("cmac_transfer").get<std::string>());
      if (settings.contains("weight_scale")) s.scale = settings.at("weight_scale").get<double>();
    } catch (const nlohmann::json::exception&) {
      throw InputError(fmt::format("{} settings: a value has the wrong type in {}", method, brief_json(settings)));
    }
    if (!std::isfinite(s.scale) || s.scale < 0)
      throw InputError(fmt::format("{} settings: 'weight_scale' must be a finite number >= 0, got {}", method, s.scale));
    return s;
  }
};

class CmacWeightsStart final : public TargetStart {
 public:
  CmacWeightsStart(std::shared_ptr<const LoadedAgent> source, IntertaskMapping mapping, CmacSettings settings)
      : source_(std::move(source)), mapping_(std::move(mapping)), settings_(settings) {}
  void apply(const std::vector<SarsaLambda*>& targets, std::uint64_t) const override {
    transfer_cmac_weights(source_->weight_sets(), mapping_, targets, settings_.rule, settings_.scale);
  }

 private:
  std::shared_ptr<const LoadedAgent> source_;
  IntertaskMapping mapping_;
  CmacSettings settings_;
};

class CmacWeightsMethod final : public TransferMethod {
 public:
  explicit CmacWeightsMethod(CmacSettings settings) : settings_(settings) {}
  std::shared_ptr<const TargetStart> prepare(std::shared_ptr<const LoadedAgent> source, const TaskSpec& target_task,
                                             const IntertaskMapping* mapping) const override {
    mapping->validate({target_task.num_state_variables(), source->info.task.num_state_variables(), target_task.num_actions(),
                       source->info.task.num_actions()});
    return std::make_shared<const CmacWeightsStart>(std::move(source), *mapping, settings_);
  }

 private:
  CmacSettings settings_;
};

class RandomWeightsStart final : public TargetStart {
 public:
  RandomWeightsStart(std::shared_ptr<const LoadedAgent> source, CmacSettings settings) : source_(std::move(source)), settings_(settings) {}
  void apply(const std::vector<SarsaLambda*>& targets, std::uint64_t seed) const override {
    sample_source_weights(source_->weight_sets(), targets, settings_.rule, derive_seed(seed, seed_streams::kRandomWeights), settings_.scale);
  }

 private:
  std::shared_ptr<const LoadedAgent> source_;
  CmacSettings settings_;
};

class RandomWeightsMethod final : public TransferMethod {
 public:
  explicit RandomWeightsMethod(CmacSettings settings) : settings_(settings) {}
  bool uses_mapping() const override { return false; }
  std::shared_ptr<const TargetStart> prepare(std::shared_ptr<const LoadedAgent> source, const TaskSpec&, const IntertaskMapping*) const override {
    return std::make_shared<const RandomWeightsStart>(std::move(source), settings_);
  }

 private:
  CmacSettings settings_;
};

std::unique_ptr<TransferMethod> make_master_blend(const nlohmann::json& settings) {
  refuse_unknown_keys(settings, "master blend", {"blend"});
  if (!settings.contains("blend")) throw InputError("master blend settings: 'blend' (weights [target action][source action]) is required");
  try {
    return std::make_unique<MasterBlendMethod>(settings.at("blend").get<std::vector<std::vector<double>>>());
  } catch (const nlohmann::json::exception&) {
    throw InputError(fmt::format("master blend settings: 'blend' must be rows of numbers, got {}", brief_json(settings.at("blend"))));
  }
}

template <typename Method>
TransferMethodFactory without_settings(const char* name) {
  return [name](const nlohmann::json& settings) -> std::unique_ptr<TransferMethod> {
    refuse_unknown_keys(settings, name, {});
    return std::make_unique<Method>();
  };
}

template <typename Method>
TransferMethodFactory with_cmac_settings(const char* name) {
  return [name](const nlohmann::json& settings) -> std::unique_ptr<TransferMethod> {
    return std::make_unique<Method>(CmacSettings::from_json(settings, name));
  };
}

// The registry, in the order names are listed: the built-in methods, then any registered.
std::vector<std::pair<std::string, TransferMethodFactory>>& registry() {
  static std::vector<std::pair<std::string, TransferMethodFactory>> methods{
      {"none", without_settings<NoTransfer>("none")},
      {"q-value reuse", without_settings<QValueReuseMethod>("q-value reuse")},
      {"master blend", make_master_blend},
      {"cmac weights", with_cmac_settings<CmacWeightsMethod>("cmac weights")},
      {"random weights", with_cmac_settings<RandomWeightsMethod>("random weights")},
  };
  return methods;
}

}  // namespace

void register_transfer_method(const std::string& name, TransferMethodFactory factory) {
  for (auto& [known, f] : registry())
    if (known == name) throw ProgrammingError("transfer method '" + name + "' is registered twice");
  registry().emplace_back(name, std::move(factory));
}

std::vector<std::string> transfer_method_names() {
  std::vector<std::string> names;
  for (const auto& [name, factory] : registry()) names.push_back(name);
  return names;
}

std::unique_ptr<TransferMethod> make_transfer_method(const std::string& name, const nlohmann::json& settings) {
  for (const auto& [known, factory] : registry())
    if (known == name) return factory(settings);
  throw InputError(fmt::format("unknown transfer method '{}' (known: {})", name, fmt::join(transfer_method_names(), ", ")));
}

}  // namespace game
