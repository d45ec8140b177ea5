#include "transfer/transferred_values.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "rl/learning_defaults.h"
#include "rl/tile_coder.h"
#include "transfer/cmac_weight_transfer.h"
#include "transfer/q_value_reuse.h"
#include "util/errors.h"

namespace game {

TransferredValues::TransferredValues(std::shared_ptr<const LoadedAgent> source, TaskSpec target_task, std::string method, double scale)
    : source_(std::move(source)), target_task_(std::move(target_task)), method_(std::move(method)), scale_(scale) {
  if (method_ != "q-value reuse" && method_ != "cmac weights")
    throw InputError(fmt::format("transferred values: unknown transfer method '{}' (q-value reuse, cmac weights)", method_));
  // An aliasing pointer: the first weight set lives as long as source_ does.
  first_ = std::shared_ptr<const SarsaLambda>(source_, source_->agent.get());
  if (!std::isfinite(scale_) || scale_ < 0)
    throw InputError(fmt::format("transferred values: the weight scale must be a finite number >= 0, got {}", scale_));
  double largest = 0;
  for (double w : first_->weights()) largest = std::max(largest, std::fabs(w));
  // Values summed over tilings and mapped variables must stay far from overflow.
  if (largest * scale_ > 1e30)
    throw InputError(fmt::format("transferred values: source weights up to {:.3g} times the weight scale {:.3g} overflow; lower the scale", largest, scale_));
}

QPrior TransferredValues::values(const IntertaskMapping& mapping) const {
  if (method_ == "q-value reuse") return QValueReuse::as_prior(std::make_shared<const QValueReuse>(first_, source_task(), target_task_, mapping));
  const LearningDefaults d = learning_defaults(target_task_);
  auto target =
      std::make_shared<SarsaLambda>(std::shared_ptr<const TileCoder>(make_tile_coder(d.tile_coding)), target_task_.num_actions(), d.sarsa, 0);
  transfer_cmac_weights(*first_, mapping, *target, scale_);
  return [target = std::shared_ptr<const SarsaLambda>(std::move(target))](const double* scaled, double* out) { target->q_values(scaled, out); };
}

}  // namespace game
