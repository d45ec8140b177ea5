#include "transfer/random_weight_control.h"

#include "util/errors.h"
#include "util/random.h"

namespace game {

void sample_source_weights(const std::vector<const SarsaLambda*>& sources, const std::vector<SarsaLambda*>& targets, std::uint64_t seed,
                           double scale) {
  std::vector<double> pool;
  for (const SarsaLambda* source : sources) pool.insert(pool.end(), source->weights().begin(), source->weights().end());
  if (pool.empty()) throw InputError("random weight control: the source agent has no weights");
  Rng rng(seed);
  for (SarsaLambda* target : targets)
    for (double& w : target->mutable_weights()) w = scale * pool[rng.below(pool.size())];
}

}  // namespace game
