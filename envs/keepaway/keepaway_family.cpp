// Keepaway's N vs M tasks as a registered family (envs/task_family.h).
//
// Learner defaults: Stone, Sutton & Kuhlmann (2005) and the GAME paper: 32 one-dimensional
// tilings per variable, alpha 0.1 (over all active tiles: alpha / (32 x variables) per tile,
// as the keepaway framework's learner divides it; alpha / 32 per tile would move Q by alpha x
// variables x delta, past the target), lambda 0, gamma 1, epsilon 0.01. Tile widths as the
// framework sets them (framework_tile_widths: 2-4 m for distances, 10 degrees for angles):
// each variable gets round(range / width) tiles over its bounds, so the widths we use are
// within half a tile of the framework's over the range (1.96 m for its 2 m on 25 x 25 m).
// Learning is measured in episode seconds by the experiment, not in steps.
//
// The hand-coded mapping (Taylor, Stone & Liu 2007) between any NvM tasks: a variable about
// keeper Ki or taker Tj maps to the same variable about K min(i, N_source) and T min(j,
// M_source) (4v3 -> 3v2: K4 acts as K3, T3 as T2); Hold -> Hold, Pass i -> Pass min(i,
// N_source).

#include <algorithm>
#include <cmath>
#include <regex>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "envs/keepaway/keepaway_config.h"
#include "envs/keepaway/keepaway_decision_process.h"
#include "envs/keepaway/keepaway_rollout.h"
#include "envs/keepaway/keeper_policy.h"
#include "envs/keepaway/server_constants.h"
#include "envs/keepaway/state_features.h"
#include "envs/keepaway/visual_sensor.h"
#include "envs/task_family.h"
#include "util/errors.h"

namespace game {

namespace {

using namespace keepaway;

// "min_ang(K4,K1,T)" with K4 beyond the source's keepers -> "min_ang(K3,K1,T)".
std::string clamp_player_indices(const std::string& name, int keepers, int takers) {
  static const std::regex player(R"(([KT])(\d+))");
  std::string out;
  std::size_t last = 0;
  for (auto it = std::sregex_iterator(name.begin(), name.end(), player); it != std::sregex_iterator(); ++it) {
    const auto& m = *it;
    out += name.substr(last, static_cast<std::size_t>(m.position()) - last);
    const int limit = m[1].str() == "K" ? keepers : takers;
    out += m[1].str() + std::to_string(std::min(std::stoi(m[2].str()), limit));
    last = static_cast<std::size_t>(m.position() + m.length());
  }
  return out + name.substr(last);
}

int index_of_variable(const TaskSpec& task, const std::string& name) {
  for (int j = 0; j < task.num_state_variables(); ++j)
    if (task.state_variables[static_cast<std::size_t>(j)].name == name) return j;
  return -1;
}

// A process of this family, as decision_process() made it.
KeepawayDecisionProcess& keepaway_process(DecisionProcess& process) {
  auto* keepaway = dynamic_cast<KeepawayDecisionProcess*>(&process);
  if (!keepaway) throw ProgrammingError(fmt::format("{} is not a Keepaway decision process", process.spec().name));
  return *keepaway;
}

class KeepawayFamily final : public TaskFamily {
 public:
  std::vector<std::string> help_names() const override { return {"keepaway-NvM", "keepaway-NvM-LxL"}; }
  bool has(const std::string& name) const override { return is_keepaway_name(name); }
  const char* kind() const override { return "smdp"; }
  const char* default_transfer_method() const override { return "cmac weights"; }  // as the paper's Keepaway experiment
  std::pair<std::string, std::string> example_pair() const override { return {"keepaway-3v2", "keepaway-4v3"}; }

  TaskSpec spec(const std::string& name) const override { return keepaway_task_spec(parse_keepaway_name(name)); }

  std::unique_ptr<DecisionProcess> decision_process(const std::string& name, const EnvironmentOptions&) const override {
    return std::make_unique<KeepawayDecisionProcess>(parse_keepaway_name(name));
  }

  LearnerDefaults learner(const TaskSpec& task) const override {
    const auto config = parse_keepaway_name(task.name);
    const auto widths = framework_tile_widths({config.keepers, config.takers});
    if (widths.size() != task.state_variables.size())
      throw InputError(fmt::format("{}: {} state variables, but {} tile widths", task.name, task.state_variables.size(), widths.size()));
    LearnerDefaults d;
    d.per_variable_tilings = true;
    d.tilings = 32;
    for (std::size_t i = 0; i < widths.size(); ++i) {
      const auto& v = task.state_variables[i];
      d.tiles.push_back(std::max(1, static_cast<int>(std::lround((v.high - v.low) / widths[i]))));
    }
    d.alpha = 0.1, d.lambda = 0.0, d.gamma = 1.0, d.epsilon = 0.01, d.threshold_steps = 0;
    return d;
  }

  MappingGenes hand_coded_mapping(const TaskSpec& source, const TaskSpec& target) const override {
    if (!is_keepaway_name(source.name) || !is_keepaway_name(target.name))
      throw InputError(fmt::format("the hand-coded Keepaway mapping is between Keepaway tasks, not {} -> {}", target.name, source.name));
    const KeepawayConfig from = parse_keepaway_name(source.name);
    MappingGenes genes;
    for (const auto& v : target.state_variables) {
      const int j = index_of_variable(source, clamp_player_indices(v.name, from.keepers, from.takers));
      if (j < 0)
        throw InputError(fmt::format("hand-coded Keepaway mapping: {} variable {} has no counterpart in {}", target.name, v.name, source.name));
      genes.state.push_back(j);
    }
    for (int a = 0; a < target.num_actions(); ++a) genes.action.push_back(std::min(a, source.num_actions() - 1));
    return genes;
  }

  // The literature's fixed keepers (keeper_policy.h), the framework's hand-coded one first.
  std::vector<std::string> fixed_policies() const override { return fixed_policy_names(); }
  std::unique_ptr<DecisionPolicy> fixed_policy(const std::string& name, DecisionProcess& process, std::uint64_t seed) const override {
    return make_fixed_policy(name, keepaway_process(process).smdp(), seed);
  }
  std::unique_ptr<RolloutRecorder> rollout_recorder(DecisionProcess& process, std::ostream* trace) const override {
    return std::make_unique<KeepawayRolloutRecorder>(keepaway_process(process), trace);
  }

  nlohmann::json info(const std::string& name) const override {
    const auto config = parse_keepaway_name(name);
    return {{"kind", kind()},
            {"keepers", config.keepers},
            {"takers", config.takers},
            {"field_size_m", config.field_size},
            {"perception", perception_name(config.perception)},
            {"visible_angle_deg", config.perception == Perception::Full ? nlohmann::json(nullptr) : nlohmann::json(visible_angle_deg(config.perception))},
            {"cycle_seconds", kCycleSeconds},
            {"decision", "when a keeper can kick the ball; reward = cycles until that keeper's next decision"},
            {"episode_length_unit", "seconds"}};
  }
};

}  // namespace

std::unique_ptr<TaskFamily> make_keepaway_family() { return std::make_unique<KeepawayFamily>(); }

}  // namespace game
