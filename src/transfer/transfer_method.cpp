#include "transfer/transfer_method.h"

#include <fmt/format.h>

#include "rl/learning_defaults.h"
#include "rl/tile_coder.h"
#include "transfer/blended_q_value_reuse.h"
#include "transfer/cmac_weight_transfer.h"
#include "transfer/q_value_reuse.h"
#include "transfer/random_weight_control.h"
#include "util/config_reader.h"
#include "util/errors.h"
#include "util/json_text.h"
#include "util/name_registry.h"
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

// A method whose start is its values as a prior on the target agent (whose own weights start at
// zero): the Q-value reuse family.
class PriorMethod : public TransferMethod {
 public:
  bool gives_prior() const final { return true; }
  std::shared_ptr<const TargetStart> prepare(std::shared_ptr<const LoadedAgent> source, const TaskSpec& target_task,
                                             const IntertaskMapping* mapping) const final {
    return std::make_shared<const PriorStart>(values(std::move(source), target_task, *mapping));
  }
};

class QValueReuseMethod final : public PriorMethod {
 public:
  // The reused values themselves: the target agent's own weights start at zero.
  QPrior values(std::shared_ptr<const LoadedAgent> source, const TaskSpec& target_task, const IntertaskMapping& mapping) const override {
    const TaskSpec& source_task = source->info.task;
    return QValueReuse::as_prior(std::make_shared<const QValueReuse>(first_set(source), source_task, target_task, mapping));
  }
};

class MasterBlendMethod final : public PriorMethod {
 public:
  explicit MasterBlendMethod(std::vector<std::vector<double>> blend) : blend_(std::move(blend)) {}
  nlohmann::json settings_json() const override { return {{"blend", blend_}}; }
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
  std::string rule_name = "jmlr2007";
  CmacTransferRule rule = CmacTransferRule::Jmlr2007;
  double scale = 1.0;

  nlohmann::json to_json() const { return {{"cmac_transfer", rule_name}, {"weight_scale", scale}}; }

  static CmacSettings from_json(const nlohmann::json& settings, const std::string& method) {
    ConfigReader r(settings, method + " settings");
    CmacSettings s;
    r.read("cmac_transfer", s.rule_name, cmac_transfer_names());
    s.rule = parse_cmac_transfer(s.rule_name);
    r.read("weight_scale", s.scale, 0.0);
    r.refuse_unknown();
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
  nlohmann::json settings_json() const override { return settings_.to_json(); }
  std::shared_ptr<const TargetStart> prepare(std::shared_ptr<const LoadedAgent> source, const TaskSpec& target_task,
                                             const IntertaskMapping* mapping) const override {
    mapping->validate(MappingSpace::between(source->info.task, target_task));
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
  nlohmann::json settings_json() const override { return settings_.to_json(); }
  bool uses_mapping() const override { return false; }
  std::shared_ptr<const TargetStart> prepare(std::shared_ptr<const LoadedAgent> source, const TaskSpec&, const IntertaskMapping*) const override {
    return std::make_shared<const RandomWeightsStart>(std::move(source), settings_);
  }

 private:
  CmacSettings settings_;
};

std::unique_ptr<TransferMethod> make_master_blend(const nlohmann::json& settings) {
  ConfigReader r(settings, "master blend settings");
  const nlohmann::json& blend = r.raw("blend");
  r.refuse_unknown();
  if (blend.is_null()) r.fail("blend", "(weights [target action][source action]) is required");
  try {
    return std::make_unique<MasterBlendMethod>(blend.get<std::vector<std::vector<double>>>());
  } catch (const nlohmann::json::exception&) {
    r.fail("blend", fmt::format("must be rows of numbers, got {}", brief_json(blend)));
  }
}

template <typename Method>
TransferMethodFactory without_settings(const char* name) {
  return [name](const nlohmann::json& settings) -> std::unique_ptr<TransferMethod> {
    ConfigReader(settings, std::string(name) + " settings").refuse_unknown();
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
NameRegistry<TransferMethodFactory>& registry() {
  static NameRegistry<TransferMethodFactory> methods{"transfer method", {
      {"none", without_settings<NoTransfer>("none")},
      {"q-value reuse", without_settings<QValueReuseMethod>("q-value reuse")},
      {"master blend", make_master_blend},
      {"cmac weights", with_cmac_settings<CmacWeightsMethod>("cmac weights")},
      {"random weights", with_cmac_settings<RandomWeightsMethod>("random weights")},
  }};
  return methods;
}

}  // namespace

void register_transfer_method(const std::string& name, TransferMethodFactory factory) { registry().add(name, std::move(factory)); }

std::vector<std::string> transfer_method_names() { return registry().names(); }

std::unique_ptr<TransferMethod> make_transfer_method(const std::string& name, const nlohmann::json& settings) {
  return registry().find(name)(settings);
}

}  // namespace game
