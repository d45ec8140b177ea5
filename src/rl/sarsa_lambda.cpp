#include "rl/sarsa_lambda.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "util/errors.h"
#include "util/scratch_buffer.h"

namespace game {

void SarsaSettings::validate() const {
  auto in_range = [](const char* name, double value, double low, double high) {
    if (!(value >= low && value <= high)) throw InputError(fmt::format("sarsa: {} must be in [{}, {}], got {}", name, low, high, value));
  };
  if (!(alpha > 0 && alpha <= 10)) throw InputError(fmt::format("sarsa: alpha must be in (0, 10], got {}", alpha));
  in_range("lambda", lambda, 0, 1);
  in_range("gamma", gamma, 0, 1);
  in_range("epsilon", epsilon, 0, 1);
  in_range("trace_cutoff", trace_cutoff, 0, 1);
}

SarsaLambda::SarsaLambda(std::shared_ptr<const TileCoder> coder, int num_actions, const SarsaSettings& settings, std::uint64_t seed)
    : coder_(std::move(coder)), num_actions_(num_actions), settings_(settings), rng_(seed) {
  if (!coder_) throw InputError("sarsa: no tile coder");
  if (num_actions < 1) throw InputError(fmt::format("sarsa: num_actions must be >= 1, got {}", num_actions));
  settings_.validate();
  const std::size_t total = coder_->num_features() * static_cast<std::size_t>(num_actions);
  if (total > std::numeric_limits<std::int32_t>::max())
    throw InputError(fmt::format("sarsa: {} weights are too many; use fewer tiles or a hashed table", total));
  weights_ = std::make_shared<std::vector<double>>(total, 0.0);
  trace_slot_.assign(total, -1);
  current_.resize(static_cast<std::size_t>(coder_->num_active()));
  next_.resize(current_.size());
  prior_current_.resize(static_cast<std::size_t>(num_actions));
  prior_next_.resize(static_cast<std::size_t>(num_actions));
}

SarsaLambda::SarsaLambda(SarsaLambda& weights_of, std::uint64_t seed)
    : coder_(weights_of.coder_),
      num_actions_(weights_of.num_actions_),
      settings_(weights_of.settings_),
      rng_(seed),
      learning_(weights_of.learning_),
      weights_(weights_of.weights_),
      current_(weights_of.current_.size()),
      next_(weights_of.next_.size()),
      prior_(weights_of.prior_),
      prior_current_(weights_of.prior_current_.size()),
      prior_next_(weights_of.prior_next_.size()),
      trace_slot_(weights_->size(), -1) {}

void SarsaLambda::set_epsilon(double epsilon) {
  SarsaSettings changed = settings_;
  changed.epsilon = epsilon;
  changed.validate();
  settings_ = changed;
}

double SarsaLambda::q_of(const FeatureIndex* features, int action, const double* prior) const {
  const double* w = weights_->data() + static_cast<std::size_t>(action) * coder_->num_features();
  double q = prior ? prior[action] : 0.0;
  for (int i = 0, n = coder_->num_active(); i < n; ++i) q += w[features[i]];
  return q;
}

const double* SarsaLambda::prior_at(const double* scaled_state, double* out) const {
  if (!prior_) return nullptr;
  prior_(scaled_state, out);
  return out;
}

// Stack room for the scratch of q_values: more active features than Keepaway 4v3's 19 x 32
// tilings, more actions than any task's, so no call allocates (larger ones fall back to the heap).
constexpr std::size_t kStackFeatures = 1024, kStackActions = 16;

double SarsaLambda::q_value(const double* scaled_state, int action) const {
  ScratchBuffer<double, kStackActions> values(static_cast<std::size_t>(num_actions_));
  q_values(scaled_state, values.data());
  return values.data()[action];
}

void SarsaLambda::q_values(const double* scaled_state, double* out) const {
  ScratchBuffer<FeatureIndex, kStackFeatures> features(static_cast<std::size_t>(coder_->num_active()));
  coder_->active_features(scaled_state, features.data());
  ScratchBuffer<double, kStackActions> prior(static_cast<std::size_t>(num_actions_));
  const double* p = prior_at(scaled_state, prior.data());
  for (int a = 0; a < num_actions_; ++a) out[a] = q_of(features.data(), a, p);
}

int SarsaLambda::choose_from_features(const FeatureIndex* features, const double* prior) {
  if (settings_.epsilon > 0 && rng_.bernoulli(settings_.epsilon)) return static_cast<int>(rng_.below(static_cast<std::uint64_t>(num_actions_)));
  double best = -std::numeric_limits<double>::infinity();
  int best_action = 0;
  int ties = 0;
  for (int a = 0; a < num_actions_; ++a) {
    const double q = q_of(features, a, prior);
    if (q > best) {
      best = q;
      best_action = a;
      ties = 1;
    } else if (q == best && rng_.below(static_cast<std::uint64_t>(++ties)) == 0) {
      best_action = a;  // reservoir sampling: each tied action is kept with probability 1/ties
    }
  }
  return best_action;
}

int SarsaLambda::choose_action(const double* scaled_state) {
  coder_->active_features(scaled_state, next_.data());
  return choose_from_features(next_.data(), prior_at(scaled_state, prior_next_.data()));
}

void SarsaLambda::clear_traces() {
  for (std::size_t k = 0; k < trace_count_; ++k) trace_slot_[trace_index_[k]] = -1;
  trace_count_ = 0;
  trace_scale_ = 1.0;
}

void SarsaLambda::set_traces(const FeatureIndex* features, int action) {
  if (trace_scale_ < 1e-150) {  // fold the common factor back in before 1 / scale overflows
    for (std::size_t k = 0; k < trace_count_; ++k) trace_value_[k] *= trace_scale_;
    trace_scale_ = 1.0;
  }
  const double one = 1.0 / trace_scale_;  // a stored value that reads as trace 1
  for (int i = 0, n = coder_->num_active(); i < n; ++i) {
    const auto w = static_cast<std::uint32_t>(weight_index(action, features[i]));
    const std::int32_t slot = trace_slot_[w];
    if (slot >= 0) {
      trace_value_[static_cast<std::size_t>(slot)] = one;  // replacing trace
      continue;
    }
    if (trace_count_ == trace_index_.size()) {
      trace_index_.push_back(0);
      trace_value_.push_back(0.0);
    }
    trace_index_[trace_count_] = w;
    trace_value_[trace_count_] = one;
    trace_slot_[w] = static_cast<std::int32_t>(trace_count_);
    ++trace_count_;
  }
}

void SarsaLambda::update(double delta, double decay) {
  // Every live trace decays by the same factor, so the decay is one multiply of the common
  // scale. The weight update is then a branch-free loop; traces that fall below the cut-off
  // are dropped in a second pass, only when there are any.
  const double step = settings_.alpha / coder_->num_active() * delta * trace_scale_;
  const double next_scale = trace_scale_ * decay;
  const double keep_from = next_scale > 0 ? settings_.trace_cutoff / next_scale : std::numeric_limits<double>::infinity();
  double* const w = weights_->data();
  const std::uint32_t* const index = trace_index_.data();
  const double* const stored = trace_value_.data();
  const std::size_t count = trace_count_;
  std::size_t below = 0;
  for (std::size_t k = 0; k < count; ++k) {
    w[index[k]] += step * stored[k];
    below += stored[k] < keep_from;
  }
  trace_scale_ = next_scale > 0 ? next_scale : 1.0;
  if (below == 0) return;
  if (below == count) {
    clear_traces();
    return;
  }
  std::size_t k = 0;
  while (k < trace_count_) {
    if (trace_value_[k] >= keep_from) {
      ++k;
      continue;
    }
    // Drop: move the last live trace into this slot and look at it next.
    trace_slot_[trace_index_[k]] = -1;
    --trace_count_;
    if (k < trace_count_) {
      trace_index_[k] = trace_index_[trace_count_];
      trace_value_[k] = trace_value_[trace_count_];
      trace_slot_[trace_index_[k]] = static_cast<std::int32_t>(k);
    }
  }
}

int SarsaLambda::begin_episode(const double* scaled_state) {
  clear_traces();
  coder_->active_features(scaled_state, current_.data());
  current_action_ = choose_from_features(current_.data(), prior_at(scaled_state, prior_current_.data()));
  if (learning_) set_traces(current_.data(), current_action_);
  return current_action_;
}

int SarsaLambda::step(double reward, const double* scaled_next, int duration) {
  if (current_action_ < 0) throw InputError("sarsa: step() before begin_episode()");
  coder_->active_features(scaled_next, next_.data());
  const double* prior_next = prior_at(scaled_next, prior_next_.data());
  const double* prior_current = prior_ ? prior_current_.data() : nullptr;
  const int next_action = choose_from_features(next_.data(), prior_next);
  if (learning_) {
    const double discount = duration == 1 ? settings_.gamma : std::pow(settings_.gamma, duration);
    const double delta = reward + discount * q_of(next_.data(), next_action, prior_next) - q_of(current_.data(), current_action_, prior_current);
    update(delta, discount * settings_.lambda);
    set_traces(next_.data(), next_action);
  }
  current_.swap(next_);
  prior_current_.swap(prior_next_);
  current_action_ = next_action;
  return next_action;
}

void SarsaLambda::end_episode(double reward, int duration) {
  if (current_action_ < 0) throw InputError("sarsa: end_episode() before begin_episode()");
  if (learning_) update(reward - q_of(current_.data(), current_action_, prior_ ? prior_current_.data() : nullptr), 0.0);
  clear_traces();
  current_action_ = -1;
}

}  // namespace game
