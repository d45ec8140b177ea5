#include "game/agent_transfer_command.h"

#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "envs/registry.h"
#include "game/file_options.h"
#include "mapping/intertask_mapping.h"
#include "rl/agent_file.h"
#include "rl/episode_runner.h"
#include "rl/learning_defaults.h"
#include "rl/sarsa_deciders.h"
#include "transfer/transfer_method.h"
#include "util/errors.h"
#include "util/json_text.h"

namespace game::cli {

namespace {

nlohmann::json method_settings(const AgentTransferOptions& o) {
  nlohmann::json settings = nlohmann::json::object();
  if (!o.settings.empty()) settings = parse_json(o.settings, "--transfer-settings");
  if (!settings.is_object()) throw InputError(fmt::format("--transfer-settings must be a JSON object, got '{}'", o.settings));
  if (o.weight_scale) settings["weight_scale"] = *o.weight_scale;
  if (o.rule) settings["cmac_transfer"] = *o.rule;
  return settings;
}

}  // namespace

void run_agent_transfer(const AgentTransferOptions& o, const GlobalOptions& global) {
  check_file_options({{"--source", o.source}}, {{"--out", o.out}});
  const auto source = std::make_shared<const LoadedAgent>(load_agent(o.source, derive_seed(global.seed, kAgentStream)));
  const TaskSpec& source_task = source->info.task;
  const std::unique_ptr<DecisionProcess> process = make_decision_process(o.target_env);
  const TaskSpec& target = process->spec();
  const TaskFamily& family = task_family(target.name);
  if (&task_family(source_task.name) != &family)
    throw InputError(fmt::format("{}: a {} agent, of another task family than {}", o.source, source_task.name, target.name));
  const std::string method_name = o.method.empty() ? family.default_transfer_method() : o.method;
  const nlohmann::json settings = method_settings(o);
  const std::unique_ptr<TransferMethod> method = make_transfer_method(method_name, settings);
  if (method->gives_prior())
    throw InputError(fmt::format("--method {} starts its target agent from a prior, which an agent file does not hold; it runs in `game experiment`",
                                 method_name));
  std::optional<IntertaskMapping> mapping;
  if (method->uses_mapping()) {
    if (o.mapping.empty()) throw InputError(fmt::format("--method {} transfers through a mapping: give --mapping", method_name));
    mapping = o.mapping == "handcoded" ? hand_coded_mapping(source_task, target) : parse_mapping(o.mapping, source_task, target);
  } else if (!o.mapping.empty()) {
    throw InputError(fmt::format("--method {} takes no mapping; leave --mapping out", method_name));
  }
  // One weight set per decider where the source has one per decider, else one shared.
  SarsaDeciders deciders(*process, learning_defaults(target).tile_coding, source->agent->settings(), source->others.empty(),
                         derive_seed(global.seed, kAgentStream));
  method->prepare(source, target, mapping ? &*mapping : nullptr)->apply(deciders.mutable_weight_sets(), global.seed);
  save_agents(o.out, deciders.weight_sets(), {target, global.seed, 0});
  nlohmann::json printed = {{"source", o.source},
                            {"source_env", source_task.name},
                            {"target_env", target.name},
                            {"method", method_name},
                            {"weight_sets", deciders.weight_sets().size()},
                            {"out", o.out}};
  if (mapping) printed.update({{"mapping", mapping_names_json(*mapping, source_task, target)}, {"mapping_id", mapping->id()}});
  printed.update(method->settings_json());
  std::cout << printed.dump(2) << std::endl;
}

}  // namespace game::cli
