#pragma once
// Linear Sarsa(lambda) over a tile coder, with replacing traces and epsilon-greedy action
// selection (ties broken uniformly at random). One weight per (action, feature), laid out
// action-major: weight index = action * num_features + feature. Weights start at zero.
//
// MDP and SMDP in one update: a transition that lasted `duration` steps (tau) with reward
// summed over them discounts the next value by gamma^tau and decays the traces by
// gamma^tau * lambda (Sutton, Precup & Singh 1999; Stone et al. 2005 for Keepaway). With
// duration 1 this is the textbook Sarsa(lambda) of Sutton & Barto (2018, section 12.7):
//   delta = r + gamma^tau Q(s', a') - Q(s, a);  w += alpha / active * delta * e;  e *= gamma^tau lambda
// and the features of the new (s', a') get trace 1 (replacing). Traces that decay below
// trace_cutoff are dropped, which bounds the work per step.

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "rl/tile_coder.h"
#include "util/random.h"

namespace game {

struct SarsaSettings {
  double alpha = 0.5;          // step size for the whole; each active tile gets alpha / active
  double lambda = 0.9;         // trace decay
  double gamma = 1.0;          // discount per step
  double epsilon = 0.0;        // exploration rate of the epsilon-greedy policy
  double trace_cutoff = 0.01;  // traces below this are set to zero

  // Throws InputError naming the first field out of range.
  void validate() const;
};

// Fixed action values added to the learned ones, Q(s, a) = w . phi(s, a) + prior(s)[a]: writes
// one value per action for a scaled state. Transfer by Q-value reuse supplies one.
using QPrior = std::function<void(const double* scaled_state, double* out)>;

class SarsaLambda {
 public:
  SarsaLambda(std::shared_ptr<const TileCoder> coder, int num_actions, const SarsaSettings& settings, std::uint64_t seed);
  // A learner with its own episode (current state, traces, action choices from `seed`) that
  // reads and updates the same weights as `weights_of`: several agents acting in one task
  // (Keepaway's keepers) learning one value function.
  SarsaLambda(SarsaLambda& weights_of, std::uint64_t seed);

  // Starts an episode in `scaled_state`: clears the traces and returns the first action.
  int begin_episode(const double* scaled_state);
  // A non-terminal transition: `reward` summed over `duration` steps led to `scaled_next`.
  // Learns (unless learning is off) and returns the next action.
  int step(double reward, const double* scaled_next, int duration = 1);
  // The terminal transition of the episode: no bootstrap.
  void end_episode(double reward, int duration = 1);

  double q_value(const double* scaled_state, int action) const;
  void q_values(const double* scaled_state, double* out) const;
  // Epsilon-greedy with random tie-breaking, from the agent's own seeded generator.
  int choose_action(const double* scaled_state);

  // From now on every action value (choice and TD error) includes the prior; the learned part
  // starts from the weights as they are. An empty function removes it.
  void set_prior(QPrior prior) { prior_ = std::move(prior); }
  void set_learning(bool on) { learning_ = on; }
  bool learning() const { return learning_; }
  void set_epsilon(double epsilon);

  const SarsaSettings& settings() const { return settings_; }
  const TileCoder& coder() const { return *coder_; }
  int num_actions() const { return num_actions_; }
  const std::vector<double>& weights() const { return *weights_; }
  // For loading and for transfer that initialises weights; the size must stay the same.
  std::vector<double>& mutable_weights() { return *weights_; }
  std::size_t live_traces() const { return trace_count_; }

 private:
  std::size_t weight_index(int action, FeatureIndex feature) const { return static_cast<std::size_t>(action) * coder_->num_features() + feature; }
  double q_of(const FeatureIndex* features, int action, const double* prior) const;
  int choose_from_features(const FeatureIndex* features, const double* prior);
  // The prior at `scaled_state` into `out`, or nullptr without a prior.
  const double* prior_at(const double* scaled_state, double* out) const;
  void update(double delta, double decay);
  void set_traces(const FeatureIndex* features, int action);
  void clear_traces();

  std::shared_ptr<const TileCoder> coder_;
  int num_actions_;
  SarsaSettings settings_;
  Rng rng_;
  bool learning_ = true;
  std::shared_ptr<std::vector<double>> weights_;  // shared by the learners built from this one

  // The current (s, a): its active features and action.
  std::vector<FeatureIndex> current_;
  std::vector<FeatureIndex> next_;
  QPrior prior_;
  std::vector<double> prior_current_, prior_next_;
  int current_action_ = -1;

  // Sparse traces: the live ones as (weight index, stored value) arrays, and each weight's
  // slot in them (-1 when not live), so replacing a trace and dropping one are O(1). A trace
  // is trace_scale_ * stored value: decaying all of them is one multiply.
  std::vector<std::uint32_t> trace_index_;
  std::vector<double> trace_value_;
  std::vector<std::int32_t> trace_slot_;
  std::size_t trace_count_ = 0;
  double trace_scale_ = 1.0;
};

}  // namespace game
