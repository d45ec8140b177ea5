#pragma once
// The _envs module's shared parts: NumPy conversion, Gymnasium's order of calls, and any task as
// its decision process (DecisionTask), which a family's own binding may extend with what its
// Python env shows beside (keepaway_binding.cpp).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "envs/registry.h"
#include "python/one_thread_at_a_time.h"
#include "python/task_dict.h"
#include "util/errors.h"

namespace game::python {

namespace py = pybind11;

inline py::array_t<double> to_array(const std::vector<double>& values) {
  return py::array_t<double>(static_cast<py::ssize_t>(values.size()), values.data());
}

inline std::string not_thread_safe(const std::string& env) {
  return "this " + env + " env is being stepped by another thread; an env is not thread-safe: give each thread its own";
}

// Gymnasium's order of calls: step only inside an episode that reset started and that has not
// ended (stepping on would run from a terminal state).
inline void check_running(bool running, bool ever_reset) {
  if (!ever_reset) throw std::runtime_error("step() called before reset(): call env.reset() to start an episode");
  if (!running) throw std::runtime_error("step() called after the episode ended (terminated or truncated): call env.reset() to start another");
}

// Any registered task as its decision process (envs/decision_process.h): decider(), state()
// from its view, act(action), for the AEC env of every SMDP family (gamerl/smdp_env.py).
class DecisionTask {
 public:
  explicit DecisionTask(const std::string& name) : DecisionTask(make_decision_process(name), "decision") {}
  virtual ~DecisionTask() = default;

  py::dict spec() const { return task_dict(process_->spec()); }
  int deciders() const { return process_->num_deciders(); }
  double reward_per_step() const { return process_->reward_per_step(); }
  void reset(std::uint64_t seed) {
    const auto claim = in_use_.claim();
    process_->reset(seed);
    ever_reset_ = true;
  }
  void act(int action) {
    const auto claim = in_use_.claim();
    check_running(!process_->done(), ever_reset_);
    py::gil_scoped_release release;
    process_->act(action);
  }
  bool done() const {
    const auto claim = in_use_.claim();
    return process_->done();
  }
  bool truncated() const {
    const auto claim = in_use_.claim();
    return process_->done() && process_->truncated();
  }
  int decider() const {
    const auto claim = in_use_.claim();
    return process_->decider();
  }
  long time() const {
    const auto claim = in_use_.claim();
    return process_->time();
  }
  // The state from decider `decider`'s view now, as if it decided: what PettingZoo's
  // observe(agent) gives any agent at any time, and each one's final observation once the
  // episode is over. For the decider it is the state it decides on.
  py::array_t<double> state_of(int decider) const {
    const auto claim = in_use_.claim();
    if (!ever_reset_) throw std::runtime_error("observe() called before reset(): call env.reset() to start an episode");
    if (decider < 0 || decider >= process_->num_deciders())
      throw InputError(fmt::format("{}: decider {} out of range 0..{}", process_->spec().name, decider, process_->num_deciders() - 1));
    std::vector<double> view;
    process_->observe(decider, view);
    return to_array(view);
  }
  std::vector<std::string> fixed_policies() const { return task_family(process_->spec().name).fixed_policies(); }
  DecisionProcess& process() const { return *process_; }
  const OneThreadAtATime& in_use() const { return in_use_; }

 protected:
  DecisionTask(std::unique_ptr<DecisionProcess> process, const std::string& what) : process_(std::move(process)), in_use_(not_thread_safe(what)) {}

  std::unique_ptr<DecisionProcess> process_;
  bool ever_reset_ = false;
  OneThreadAtATime in_use_;
};

}  // namespace game::python
