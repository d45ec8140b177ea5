// Mountain Car's tasks, mc2d and mc3d, as a registered family (envs/task_family.h).
//
// Learner defaults, from the literature:
//   mc2d: Sutton & Barto (2018, section 10.1): 8 tilings of 8 x 8, alpha 0.5 (0.5/8 per tile),
//         lambda 0.9, gamma 1, epsilon 0 (zero weights explore optimistically); learned at 200
//         steps per episode, where that learner settles.
//   mc3d: the GAME paper's target learner: 8 tilings, alpha 0.75, lambda 0.99, gamma 1,
//         epsilon 0.01; 8 tiles per variable (the paper does not say; 8 matches MC2D); learned
//         at the paper's 1000 steps per episode.
// The hand-coded mapping (the paper's), MC3D -> MC2D: x, y -> x; x_dot, y_dot -> x_dot;
// Neutral -> Neutral; West, South -> Left; East, North -> Right.

#include <map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "envs/mdp_decision_process.h"
#include "envs/mountain_car.h"
#include "envs/task_family.h"
#include "util/errors.h"

namespace game {

namespace {

int index_of(const std::vector<std::string>& names, const std::string& name) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  throw ProgrammingError("Mountain Car has no '" + name + "'");
}

class MountainCarFamily final : public TaskFamily {
 public:
  std::vector<std::string> help_names() const override { return {"mc2d", "mc3d"}; }
  bool has(const std::string& name) const override { return name == "mc2d" || name == "mc3d"; }
  const char* kind() const override { return "mdp"; }
  const char* default_transfer_method() const override { return "q-value reuse"; }  // as the paper's Mountain Car experiment
  std::pair<std::string, std::string> example_pair() const override { return {"mc2d", "mc3d"}; }

  TaskSpec spec(const std::string& name) const override { return environment(name, {})->spec(); }

  std::unique_ptr<DecisionProcess> decision_process(const std::string& name, const EnvironmentOptions& options) const override {
    return std::make_unique<MdpDecisionProcess>(environment(name, options));
  }

  std::unique_ptr<Environment> environment(const std::string& name, const EnvironmentOptions& options) const override {
    auto config = name == "mc2d" ? MountainCarConfig::mc2d() : MountainCarConfig::mc3d();
    config.max_steps = options.max_steps;
    return std::make_unique<MountainCar>(config);
  }

  LearnerDefaults learner(const TaskSpec& task) const override {
    LearnerDefaults d;
    d.tilings = 8;
    d.tiles.assign(static_cast<std::size_t>(task.num_state_variables()), 8);
    if (task.name == "mc2d") {
      d.alpha = 0.5, d.lambda = 0.9, d.epsilon = 0.0, d.threshold_steps = 200;
    } else {
      d.alpha = 0.75, d.lambda = 0.99, d.epsilon = 0.01, d.threshold_steps = 1000;
    }
    return d;
  }

  MappingGenes hand_coded_mapping(const TaskSpec& source, const TaskSpec& target) const override {
    if (source.name != "mc2d" || target.name != "mc3d")
      throw InputError(fmt::format("the hand-coded Mountain Car mapping is mc3d -> mc2d, not {} -> {}", target.name, source.name));
    static const std::map<std::string, std::string> variables{{"x", "x"}, {"x_dot", "x_dot"}, {"y", "x"}, {"y_dot", "x_dot"}};
    static const std::map<std::string, std::string> actions{
        {"Neutral", "Neutral"}, {"West", "Left"}, {"East", "Right"}, {"South", "Left"}, {"North", "Right"}};
    std::vector<std::string> source_variables;
    for (const auto& v : source.state_variables) source_variables.push_back(v.name);
    MappingGenes genes;
    for (const auto& v : target.state_variables) genes.state.push_back(index_of(source_variables, variables.at(v.name)));
    for (const auto& a : target.actions) genes.action.push_back(index_of(source.actions, actions.at(a)));
    return genes;
  }

  // At the goal: every position at kGoalPosition or beyond (and, in mc2d, the velocity >= 0).
  std::function<bool(const double*)> terminal_test(const TaskSpec& task) const override {
    const MountainCarConfig config = task.name == "mc2d" ? MountainCarConfig::mc2d() : MountainCarConfig::mc3d();
    return [config](const double* raw) { return MountainCar::is_goal(config, raw); };
  }

  nlohmann::json info(const std::string&) const override { return {{"kind", kind()}}; }
};

}  // namespace

std::unique_ptr<TaskFamily> make_mountain_car_family() { return std::make_unique<MountainCarFamily>(); }

}  // namespace game
