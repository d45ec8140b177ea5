#pragma once
// Transfer methods by name: how a source agent, through an intertask mapping, starts the target
// agent (its initial weights, or a prior it acts on), and the values that start gives before
// any target learning (what the offline objectives of src/objectives/ judge). The built-in
// methods, with their settings as JSON:
//   "none":           {}                     the target agent learns from zero weights
//   "q-value reuse":  {}                     a prior of reused source values (q_value_reuse.h)
//   "master blend":   {"blend": [[w]]}       a prior blending every source action, weights
//                                            [target action][source action] (blended_q_value_reuse.h)
//   "cmac weights":   {"cmac_transfer", "weight_scale"}  weights through the mapping
//                                            (cmac_weight_transfer.h; "jmlr2007", 1 by default)
//   "random weights": {"cmac_transfer", "weight_scale"}  the paper's control: the same values
//                                            drawn at random, no mapping (random_weight_control.h)
// A task family names its default (TaskFamily::default_transfer_method). A new method is one
// file and one line in the registry (transfer_method.cpp), or, from outside the library (a
// test, a plug-in), one register_transfer_method call.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "envs/environment.h"
#include "mapping/intertask_mapping.h"
#include "rl/agent_file.h"
#include "rl/sarsa_lambda.h"

namespace game {

// What a method makes of one source agent and one mapping, ready for any number of trials.
class TargetStart {
 public:
  virtual ~TargetStart() = default;
  // Starts a target agent made for learning (zero weights): `targets` are its weight sets (one,
  // or one per decider), each given its initial weights or its prior. `seed` seeds what a
  // method draws (the trial's seed; each method derives its own stream). Thread-safe.
  virtual void apply(const std::vector<SarsaLambda*>& targets, std::uint64_t seed) const = 0;
};

// A start that gives every weight set the same prior (the Q-value reuse family).
class PriorStart final : public TargetStart {
 public:
  explicit PriorStart(QPrior prior) : prior_(std::move(prior)) {}
  void apply(const std::vector<SarsaLambda*>& targets, std::uint64_t seed) const override;
  const QPrior& prior() const { return prior_; }

 private:
  QPrior prior_;
};

class TransferMethod {
 public:
  virtual ~TransferMethod() = default;
  // Whether it transfers through a mapping ("none" and the random-weights control do not).
  virtual bool uses_mapping() const { return true; }
  // Its settings, defaults filled in, as make_transfer_method reads them.
  virtual nlohmann::json settings_json() const { return nlohmann::json::object(); }
  // Whether its start is a prior the target agent acts on (Q-value reuse, MASTER's blend)
  // rather than weights, which an agent file does not hold.
  virtual bool gives_prior() const { return false; }
  // The start for `target_task`'s agent from `source` through `mapping` (nullptr exactly when
  // !uses_mapping()). Throws InputError when the source, the mapping and the target do not fit.
  virtual std::shared_ptr<const TargetStart> prepare(std::shared_ptr<const LoadedAgent> source, const TaskSpec& target_task,
                                                     const IntertaskMapping* mapping) const = 0;
  // The values a fresh target agent (the target task's default tiling) acts on after the start,
  // before any learning: out[a] for every target action at a scaled target state. Thread-safe,
  // holds what it needs. The default starts such an agent from seed 0 and reads its values.
  virtual QPrior values(std::shared_ptr<const LoadedAgent> source, const TaskSpec& target_task, const IntertaskMapping& mapping) const;
};

using TransferMethodFactory = std::function<std::unique_ptr<TransferMethod>(const nlohmann::json& settings)>;

// Adds `name` after the built-in methods; a name registered twice is a ProgrammingError.
void register_transfer_method(const std::string& name, TransferMethodFactory factory);

// Throws InputError for an unknown name (naming the known ones), an unknown key or a bad value.
std::unique_ptr<TransferMethod> make_transfer_method(const std::string& name, const nlohmann::json& settings = nlohmann::json::object());
std::vector<std::string> transfer_method_names();

}  // namespace game
