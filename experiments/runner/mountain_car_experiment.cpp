#include "experiments/runner/mountain_car_experiment.h"

#include "experiments/runner/mountain_car_domain.h"
#include "experiments/runner/pipeline.h"

namespace game {

nlohmann::json run_mountain_car_experiment(const MountainCarExperimentConfig& config, const ExperimentOptions& options,
                                           const ExperimentProgress& progress) {
  MountainCarDomain domain(config);
  return run_experiment(domain, options, progress);
}

}  // namespace game
