#include "mapping/intertask_mapping.h"

#include <sstream>

#include <algorithm>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "envs/registry.h"
#include "util/comma_list.h"
#include "util/errors.h"

namespace game {

std::string IntertaskMapping::state_id() const { return fmt::format("{}", fmt::join(state, ",")); }

std::string IntertaskMapping::id() const { return fmt::format("{}|{}", fmt::join(state, ","), fmt::join(action, ",")); }

void IntertaskMapping::validate(const MappingSpace& space) const {
  if (static_cast<int>(state.size()) != space.target_variables)
    throw InputError(fmt::format("mapping: {} state genes given, the target task has {} state variables", state.size(), space.target_variables));
  if (static_cast<int>(action.size()) != space.target_actions)
    throw InputError(fmt::format("mapping: {} action genes given, the target task has {} actions", action.size(), space.target_actions));
  for (std::size_t j = 0; j < state.size(); ++j)
    if (state[j] < 0 || state[j] >= space.source_variables)
      throw InputError(fmt::format("mapping: state gene {} = {} is out of range 0..{}", j, state[j], space.source_variables - 1));
  for (std::size_t i = 0; i < action.size(); ++i)
    if (action[i] < 0 || action[i] >= space.source_actions)
      throw InputError(fmt::format("mapping: action gene {} = {} is out of range 0..{}", i, action[i], space.source_actions - 1));
}

std::string describe(const IntertaskMapping& mapping, const TaskSpec& source, const TaskSpec& target) {
  std::vector<std::string> states, actions;
  for (std::size_t j = 0; j < mapping.state.size(); ++j)
    states.push_back(target.state_variables[j].name + "->" + source.state_variables[static_cast<std::size_t>(mapping.state[j])].name);
  for (std::size_t i = 0; i < mapping.action.size(); ++i)
    actions.push_back(target.actions[i] + "->" + source.actions[static_cast<std::size_t>(mapping.action[i])]);
  return fmt::format("{{{} | {}}}", fmt::join(states, ", "), fmt::join(actions, ", "));
}

nlohmann::json mapping_names_json(const IntertaskMapping& mapping, const TaskSpec& source, const TaskSpec& target) {
  nlohmann::json state = nlohmann::json::object(), action = nlohmann::json::object();
  for (std::size_t j = 0; j < mapping.state.size(); ++j)
    state[target.state_variables[j].name] = source.state_variables[static_cast<std::size_t>(mapping.state[j])].name;
  for (std::size_t i = 0; i < mapping.action.size(); ++i) action[target.actions[i]] = source.actions[static_cast<std::size_t>(mapping.action[i])];
  return {{"state", state}, {"action", action}};
}

namespace {

std::vector<int> parse_genes(const std::string& text, const std::vector<std::string>& names, const char* chromosome) {
  std::vector<int> genes;
  for (const std::string& item : split_comma_list(text)) {
    int gene = -1;
    for (std::size_t k = 0; k < names.size(); ++k)
      if (names[k] == item) gene = static_cast<int>(k);
    if (gene < 0) {
      char* end = nullptr;
      const long value = std::strtol(item.c_str(), &end, 10);
      if (item.empty() || *end != '\0')
        throw InputError(fmt::format("mapping: {} gene '{}' is neither an index nor a source name ({})", chromosome, item, fmt::join(names, ", ")));
      if (value < 0 || value >= static_cast<long>(names.size()))
        throw InputError(fmt::format("mapping: {} gene {} = {} is out of range 0..{}", chromosome, genes.size(), value, names.size() - 1));
      gene = static_cast<int>(value);
    }
    genes.push_back(gene);
  }
  return genes;
}

}  // namespace

IntertaskMapping parse_mapping(const std::string& text, const TaskSpec& source, const TaskSpec& target) {
  const auto bar = text.find('|');
  if (bar == std::string::npos || text.find('|', bar + 1) != std::string::npos)
    throw InputError(fmt::format("mapping: '{}' must be \"state genes|action genes\", e.g. \"0,1,0,1|1,0,2,0,2\"", text));
  std::vector<std::string> variable_names;
  for (const auto& v : source.state_variables) variable_names.push_back(v.name);
  IntertaskMapping mapping{parse_genes(text.substr(0, bar), variable_names, "state"), parse_genes(text.substr(bar + 1), source.actions, "action")};
  mapping.validate(MappingSpace::between(source, target));
  return mapping;
}

IntertaskMapping hand_coded_mapping(const TaskSpec& source, const TaskSpec& target) {
  const TaskFamily& family = task_family(target.name);
  if (&family != &task_family(source.name))
    throw InputError(fmt::format("no hand-coded mapping from {} to {}: they are tasks of different families", target.name, source.name));
  const MappingGenes genes = family.hand_coded_mapping(source, target);
  IntertaskMapping mapping{genes.state, genes.action};
  mapping.validate(MappingSpace::between(source, target));
  return mapping;
}

}  // namespace game
