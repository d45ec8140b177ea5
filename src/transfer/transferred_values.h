#pragma once
// The action values a mapping carries into the target task before any target learning, by a
// registered transfer method (transfer_method.h: TransferMethod::values): what the offline
// scores of a mapping (src/objectives/) judge without learning in the target. For the domains'
// methods: "q-value reuse" gives Q_T(s, a) = sum_k Q_source(pi_k(s), action[a]); "cmac weights"
// the values of a fresh target agent (the target task's default tiling) after the CMAC transfer
// by its settings' rule and weight scale.

#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "envs/environment.h"
#include "mapping/intertask_mapping.h"
#include "rl/agent_file.h"
#include "rl/sarsa_lambda.h"
#include "transfer/transfer_method.h"

namespace game {

class TransferredValues {
 public:
  // Throws InputError for an unknown method or bad settings (make_transfer_method), or source
  // weights that the method's sums would carry towards overflow.
  TransferredValues(std::shared_ptr<const LoadedAgent> source, TaskSpec target_task, std::string method,
                    const nlohmann::json& settings = nlohmann::json::object());

  // out[a] for every target action at a scaled target state; thread-safe, holds what it needs.
  QPrior values(const IntertaskMapping& mapping) const;
  const TaskSpec& source_task() const { return source_->info.task; }
  const TaskSpec& target_task() const { return target_task_; }
  const std::string& method() const { return method_; }

 private:
  std::shared_ptr<const LoadedAgent> source_;
  TaskSpec target_task_;
  std::string method_;
  std::unique_ptr<TransferMethod> transfer_;
};

}  // namespace game
