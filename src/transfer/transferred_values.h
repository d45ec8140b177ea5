#pragma once
// The action values a mapping carries into the target task before any target learning, made
// by the domain's own transfer method: what the offline scores of a mapping (src/objectives/)
// judge without learning in the target.
//   "q-value reuse": Q_T(s, a) = sum_k Q_source(pi_k(s), action[a]) (q_value_reuse.h);
//   "cmac weights":  the values of a fresh target agent (the target task's default tiling)
//                    after transfer_cmac_weights from the source's first weight set, times
//                    `scale` (cmac_weight_transfer.h).

#include <memory>
#include <string>

#include "envs/environment.h"
#include "mapping/intertask_mapping.h"
#include "rl/agent_file.h"
#include "rl/sarsa_lambda.h"

namespace game {

class TransferredValues {
 public:
  // Throws InputError for a method other than the two above.
  TransferredValues(std::shared_ptr<const LoadedAgent> source, TaskSpec target_task, std::string method, double scale = 1.0);

  // out[a] for every target action at a scaled target state; thread-safe, holds what it needs.
  QPrior values(const IntertaskMapping& mapping) const;
  const TaskSpec& source_task() const { return source_->info.task; }
  const TaskSpec& target_task() const { return target_task_; }
  const std::string& method() const { return method_; }

 private:
  std::shared_ptr<const LoadedAgent> source_;
  std::shared_ptr<const SarsaLambda> first_;  // shares source_'s first weight set
  TaskSpec target_task_;
  std::string method_;
  double scale_ = 1.0;
};

}  // namespace game
