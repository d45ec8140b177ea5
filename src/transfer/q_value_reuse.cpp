#include "transfer/q_value_reuse.h"

#include <algorithm>

#include <fmt/format.h>

#include "util/errors.h"

namespace game {

QValueReuse::QValueReuse(std::shared_ptr<const SarsaLambda> source, const TaskSpec& source_task, const TaskSpec& target_task,
                         IntertaskMapping mapping)
    : source_(std::move(source)), mapping_(std::move(mapping)), source_actions_(source_task.num_actions()) {
  mapping_.validate(MappingSpace::between(source_task, target_task));
  if (!source_ || source_->num_actions() != source_task.num_actions() || source_->coder().num_variables() != source_task.num_state_variables())
    throw InputError(fmt::format("q-value reuse: the source agent does not fit task '{}'", source_task.name));
  preimage_.resize(static_cast<std::size_t>(source_task.num_state_variables()));
  for (std::size_t j = 0; j < mapping_.state.size(); ++j) preimage_[static_cast<std::size_t>(mapping_.state[j])].push_back(static_cast<int>(j));
  for (const auto& list : preimage_) copies_ = std::max(copies_, static_cast<int>(list.size()));
}

namespace {

// Per-thread scratch for the hot path: the prior runs on every step of every trial (trials run
// in parallel and share one QValueReuse), so it reuses buffers that only grow instead of
// allocating two or three vectors per call.
struct ReuseScratch {
  std::vector<double> state, q, sum;
};
ReuseScratch& scratch() {
  thread_local ReuseScratch s;
  return s;
}

}  // namespace

void QValueReuse::fill_source_state(const double* target_scaled, int k, double* state) const {
  for (std::size_t i = 0; i < preimage_.size(); ++i)
    state[i] = preimage_[i].empty() ? 0.5 : target_scaled[preimage_[i][static_cast<std::size_t>(k) % preimage_[i].size()]];
}

std::vector<double> QValueReuse::source_state(const double* target_scaled, int k) const {
  std::vector<double> state(preimage_.size());
  fill_source_state(target_scaled, k, state.data());
  return state;
}

void QValueReuse::source_values(const double* target_scaled, double* out) const {
  ReuseScratch& s = scratch();
  s.state.resize(preimage_.size());
  s.q.resize(static_cast<std::size_t>(source_actions_));
  std::fill(out, out + source_actions_, 0.0);
  for (int k = 0; k < copies_; ++k) {
    fill_source_state(target_scaled, k, s.state.data());
    source_->q_values(s.state.data(), s.q.data());
    for (std::size_t b = 0; b < s.q.size(); ++b) out[b] += s.q[b];
  }
}

void QValueReuse::operator()(const double* target_scaled, double* out) const {
  // Its own buffer: source_values uses state and q.
  std::vector<double>& sum = scratch().sum;
  sum.resize(static_cast<std::size_t>(source_actions_));
  source_values(target_scaled, sum.data());
  for (std::size_t a = 0; a < mapping_.action.size(); ++a) out[a] = sum[static_cast<std::size_t>(mapping_.action[a])];
}

QPrior QValueReuse::as_prior(std::shared_ptr<const QValueReuse> reuse) {
  return [reuse](const double* scaled, double* out) { (*reuse)(scaled, out); };
}

}  // namespace game
