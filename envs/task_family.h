#pragma once
// A family of registered tasks (Mountain Car's mc2d and mc3d; Keepaway's N vs M) and the task
// properties each brings besides its dynamics, after OpenSpiel's registration of games by name
// (open_spiel/spiel.h): the names it answers to, each task's spec and decision process (and
// the single-agent step interface where it has one), the learner its agents use unless told
// otherwise, the hand-coded mapping between two of its tasks, and what `game env info` says of
// how it runs. Generic code (rl/, mapping/, data/, the CLI) asks the family, never a name.
//
// The families are listed once, in envs/CMakeLists.txt (GAME_TASK_FAMILIES), which generates
// the registry's list (task_families.cpp in the build folder): a new family is its own files,
// a `make_NAME_family()` and one word in that list.

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "envs/decision_process.h"
#include "envs/environment.h"
#include "envs/rollout_recorder.h"

namespace game {

struct EnvironmentOptions {
  int max_steps = 5000;  // episode cap for step-based tasks
};

// The learner a task's agents use unless told otherwise, in plain numbers (rl/learning_defaults.h
// turns them into tile-coding and Sarsa(lambda) settings; envs/ stays free of rl/).
struct LearnerDefaults {
  bool per_variable_tilings = false;  // one-dimensional tilings per variable; else joint tilings over all
  int tilings = 8;
  std::vector<int> tiles;  // tiles across each state variable's bounds
  double alpha = 0.5, lambda = 0.9, gamma = 1.0, epsilon = 0.0;
  // The moving average of steps per episode (window 10) that counts as learned; 0 where the
  // task's experiment measures learning otherwise (Keepaway: episode seconds).
  double threshold_steps = 0;
};

// A mapping's genes: target variable -> source variable, target action -> source action.
struct MappingGenes {
  std::vector<int> state, action;
};

class TaskFamily {
 public:
  virtual ~TaskFamily() = default;

  // The names for help texts ("mc2d", "keepaway-NvM-LxL").
  virtual std::vector<std::string> help_names() const = 0;
  // Whether `name` is this family's, malformed ones included, so that spec() can say what is
  // wrong with them.
  virtual bool has(const std::string& name) const = 0;
  // "mdp" or "smdp" (DecisionProcess::kind), without making the task.
  virtual const char* kind() const = 0;

  virtual TaskSpec spec(const std::string& name) const = 0;
  virtual std::unique_ptr<DecisionProcess> decision_process(const std::string& name, const EnvironmentOptions& options) const = 0;
  // The single-agent step interface; nullptr where the task has none (several deciders).
  virtual std::unique_ptr<Environment> environment(const std::string& name, const EnvironmentOptions& options) const;

  virtual LearnerDefaults learner(const TaskSpec& task) const = 0;
  // The hand-coded mapping from `target` to `source`, two tasks of this family; throws
  // InputError where the family has none between them.
  virtual MappingGenes hand_coded_mapping(const TaskSpec& source, const TaskSpec& target) const = 0;
  // The transfer method its agents take a mapping by, where no method is named: a name
  // registered in transfer/transfer_method.h ("q-value reuse", "cmac weights").
  virtual const char* default_transfer_method() const = 0;
  // A source and a target task of the family, which its hand-coded mapping pairs (the paper's
  // pair where there is one): what the conformance suite (tests/conformance_test.cpp) runs
  // every registered family on.
  virtual std::pair<std::string, std::string> example_pair() const = 0;
  // The task's terminal states as a test of a raw state, where it declares them in closed form
  // (Mountain Car's goal); empty where it does not (Keepaway's end is the referee's call).
  virtual std::function<bool(const double* raw_state)> terminal_test(const TaskSpec& task) const;
  // What `game env info` adds to the spec: "kind" and how the task runs.
  virtual nlohmann::json info(const std::string& name) const = 0;

  // The fixed policies `game env rollout --policy` runs on the family's decision processes,
  // the default first; every family has "random" (UniformRandomPolicy).
  virtual std::vector<std::string> fixed_policies() const { return {"random"}; }
  // Policy `name` for `process` (made by decision_process()), drawing from `seed`; throws
  // InputError for a name not in fixed_policies().
  virtual std::unique_ptr<DecisionPolicy> fixed_policy(const std::string& name, DecisionProcess& process, std::uint64_t seed) const;
  // The rollout's recorder for `process` (made by decision_process()); `trace`: where to write
  // every decision and base step, nullptr for none. The default records nothing and throws
  // InputError for a trace, which the family does not write.
  virtual std::unique_ptr<RolloutRecorder> rollout_recorder(DecisionProcess& process, std::ostream* trace) const;
};

// Every registered family, in GAME_TASK_FAMILIES order (generated: task_families.cpp.in).
std::vector<std::unique_ptr<TaskFamily>> make_task_families();

}  // namespace game
