#include "relay_family.h"

#include <algorithm>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "envs/registry.h"
#include "util/errors.h"
#include "util/random.h"

namespace game::testing {

namespace {

constexpr double kField = 10.0;          // m: every variable's upper bound
constexpr double kStepSeconds = 0.1;     // a base step
constexpr long kTimeLimit = 2000;        // base steps
constexpr int kPassSteps = 2;

// "relay-N", N in 2..6; 0 for any other name.
int runners_of(const std::string& name) {
  if (name.rfind("relay-", 0) != 0 || name.size() != 7) return 0;
  const int n = name[6] - '0';
  return n >= 2 && n <= 6 ? n : 0;
}

TaskSpec relay_spec(const std::string& name) {
  const int n = runners_of(name);
  if (n == 0) throw InputError(fmt::format("unknown relay task '{}' (relay-2 .. relay-6)", name));
  TaskSpec spec{name, {{"chaser_distance", 0.0, kField}}, {"Hold"}};
  for (int k = 1; k < n; ++k) {
    spec.state_variables.push_back({fmt::format("open_{}", k), 0.0, kField});
    spec.actions.push_back(fmt::format("Pass{}", k));
  }
  return spec;
}

class RelayProcess final : public DecisionProcess {
 public:
  explicit RelayProcess(const std::string& name) : spec_(relay_spec(name)), runners_(runners_of(name)) {}

  const TaskSpec& spec() const override { return spec_; }
  const char* kind() const override { return "smdp"; }
  const char* time_unit() const override { return "step"; }
  double seconds_per_step() const override { return kStepSeconds; }
  double reward_per_step() const override { return 1.0; }
  int num_deciders() const override { return runners_; }

  void reset(std::uint64_t seed) override {
    rng_ = Rng(seed);
    holder_ = 0;
    time_ = 0;
    done_ = truncated_ = false;
    chaser_ = rng_.uniform(4.0, 8.0);
    open_.assign(static_cast<std::size_t>(runners_), 0.0);  // by runner; the holder's own is unused
    for (double& o : open_) o = rng_.uniform(0.0, kField);
    view(holder_, state_);
  }
  bool done() const override { return done_; }
  bool truncated() const override { return truncated_; }
  int decider() const override { return done_ ? -1 : holder_; }
  const std::vector<double>& state() const override { return state_; }
  // Runner k's view: the chaser's distance (5 m further for a runner without the baton) and its
  // teammates' openness in its passing order.
  void observe(int decider, std::vector<double>& out) const override { view(decider, out); }

  void act(int action) override {
    if (done_) throw InputError(fmt::format("{}: act() after the episode ended", spec_.name));
    if (action < 0 || action >= spec_.num_actions())
      throw InputError(fmt::format("{}: action {} is out of range (0..{})", spec_.name, action, spec_.num_actions() - 1));
    const int acting = holder_;
    if (action == 0) {
      step(acting, action, [&] { return (chaser_ -= rng_.uniform(0.5, 1.5)) <= 0.0; });
    } else {
      const int receiver = (holder_ + action) % runners_;
      const bool reached = rng_.uniform() < open_[static_cast<std::size_t>(receiver)] / kField;
      for (int s = 0; s < kPassSteps && !done_; ++s) {
        const bool last = s + 1 == kPassSteps;
        step(acting, action, [&] {
          if (!last) return false;
          if (!reached) return true;
          holder_ = receiver;
          chaser_ = rng_.uniform(3.0, 8.0);
          return false;
        });
      }
    }
    if (!done_ && time_ >= kTimeLimit) done_ = truncated_ = true;
    view(holder_, state_);
  }
  long time() const override { return time_; }
  void set_base_step_observer(BaseStepObserver observer) override { observer_ = std::move(observer); }

 private:
  // One base step of `acting` in control: `ends` moves the world and says whether the chaser
  // took the baton.
  template <class Ends>
  void step(int acting, int action, Ends ends) {
    std::vector<double> before;
    if (observer_) view(acting, before);
    for (double& o : open_) o = std::clamp(o + rng_.uniform(-1.0, 1.0), 0.0, kField);
    ++time_;
    const bool caught = ends();
    if (caught) done_ = true;
    if (observer_) {
      std::vector<double> after;
      view(acting, after);
      observer_({acting, &before, action, &after, caught});
    }
  }

  void view(int runner, std::vector<double>& out) const {
    out.assign(static_cast<std::size_t>(spec_.num_state_variables()), 0.0);
    out[0] = std::clamp(runner == holder_ ? chaser_ : chaser_ + 5.0, 0.0, kField);
    for (int k = 1; k < runners_; ++k) out[static_cast<std::size_t>(k)] = open_[static_cast<std::size_t>((runner + k) % runners_)];
  }

  TaskSpec spec_;
  int runners_;
  Rng rng_{0};
  int holder_ = 0;
  long time_ = 0;
  bool done_ = false, truncated_ = false;
  double chaser_ = 0;
  std::vector<double> open_;
  std::vector<double> state_;
  BaseStepObserver observer_;
};

class RelayFamily final : public TaskFamily {
 public:
  std::vector<std::string> help_names() const override { return {"relay-N"}; }
  bool has(const std::string& name) const override { return runners_of(name) != 0; }
  const char* kind() const override { return "smdp"; }
  const char* default_transfer_method() const override { return "cmac weights"; }
  std::pair<std::string, std::string> example_pair() const override { return {"relay-2", "relay-3"}; }
  TaskSpec spec(const std::string& name) const override { return relay_spec(name); }
  std::unique_ptr<DecisionProcess> decision_process(const std::string& name, const EnvironmentOptions&) const override {
    return std::make_unique<RelayProcess>(name);
  }
  LearnerDefaults learner(const TaskSpec& task) const override {
    LearnerDefaults d;
    d.per_variable_tilings = true;
    d.tilings = 4;
    d.tiles.assign(static_cast<std::size_t>(task.num_state_variables()), 5);
    d.alpha = 0.1, d.lambda = 0.5, d.gamma = 1.0, d.epsilon = 0.05;
    return d;
  }
  // Extra teammates and passes map to the last ones the source has, as Keepaway's do.
  MappingGenes hand_coded_mapping(const TaskSpec& source, const TaskSpec& target) const override {
    if (!has(source.name) || !has(target.name)) throw InputError(fmt::format("no hand-coded relay mapping {} -> {}", target.name, source.name));
    MappingGenes genes;
    for (int j = 0; j < target.num_state_variables(); ++j) genes.state.push_back(std::min(j, source.num_state_variables() - 1));
    for (int a = 0; a < target.num_actions(); ++a) genes.action.push_back(std::min(a, source.num_actions() - 1));
    return genes;
  }
  nlohmann::json info(const std::string& name) const override {
    return {{"kind", kind()}, {"deciders", runners_of(name)}, {"seconds_per_step", kStepSeconds}, {"time_limit_steps", kTimeLimit}};
  }
};

// The one registration line a plug-in family needs, run before any test.
const bool registered = (register_task_family(make_relay_family()), true);

}  // namespace

std::unique_ptr<TaskFamily> make_relay_family() { return std::make_unique<RelayFamily>(); }

}  // namespace game::testing
