#include "transfer/transferred_values.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "util/errors.h"

namespace game {

TransferredValues::TransferredValues(std::shared_ptr<const LoadedAgent> source, TaskSpec target_task, std::string method,
                                     const nlohmann::json& settings)
    : source_(std::move(source)), target_task_(std::move(target_task)), method_(std::move(method)), transfer_(make_transfer_method(method_, settings)) {
  const double scale = settings.is_object() ? settings.value("weight_scale", 1.0) : 1.0;
  double largest = 0;
  for (double w : source_->agent->weights()) largest = std::max(largest, std::fabs(w));
  // Values summed over tilings and mapped variables must stay far from overflow.
  if (largest * scale > 1e30)
    throw InputError(fmt::format("transferred values: source weights up to {:.3g} times the weight scale {:.3g} overflow; lower the scale", largest, scale));
}

QPrior TransferredValues::values(const IntertaskMapping& mapping) const { return transfer_->values(source_, target_task_, mapping); }

}  // namespace game
