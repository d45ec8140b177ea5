#include "objectives/mapping_objective.h"

#include <fmt/format.h>

#include "util/errors.h"
#include "util/parallel_jobs.h"

namespace game {

double MappingObjective::action_score(const std::vector<int>&, int, int) {
  throw InputError(fmt::format("objective '{}' scores whole mappings, not single action mappings: search it with game, rmhc or map-elites", name_));
}

std::vector<double> MappingObjective::fitness_batch(const std::vector<IntertaskMapping>& mappings) {
  std::vector<double> out(mappings.size());
  run_parallel_jobs(mappings.size(), threads_, [&](std::size_t i) { out[i] = score(mappings[i]); });
  return out;
}

}  // namespace game
