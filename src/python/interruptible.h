#pragma once
// Ctrl-C for long C++ calls from Python. Python runs its signal handlers only in the main thread
// and only between bytecodes, so a call that works for minutes with the GIL released would
// ignore Ctrl-C until it returned. run_interruptibly runs the work on its own thread, GIL
// released, while the calling thread polls Python's handlers; when one raises (KeyboardInterrupt),
// the work is told to stop, and the exception is raised once the work has stopped.
//
// The work stops where it checks its StopFlag (StoppableFitness checks it at every evaluation),
// by throwing Stopped out of the search: no searcher needs to know.

#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <future>
#include <optional>
#include <vector>

#include "search/mapping_fitness.h"

namespace game::python {

struct Stopped {};  // thrown by StopFlag::check once a stop was asked for

class StopFlag {
 public:
  void check() const {
    if (stop_.load(std::memory_order_relaxed)) throw Stopped{};
  }
  void stop() { stop_.store(true, std::memory_order_relaxed); }

 private:
  std::atomic<bool> stop_{false};
};

// A fitness that checks `stop` before each evaluation and otherwise is `inner`.
class StoppableFitness final : public MappingFitness {
 public:
  StoppableFitness(std::unique_ptr<MappingFitness> inner, const StopFlag& stop) : inner_(std::move(inner)), stop_(stop) {}

  MappingSpace space() const override { return inner_->space(); }
  double action_score(const std::vector<int>& state, int target_action, int source_action) override {
    stop_.check();
    return inner_->action_score(state, target_action, source_action);
  }
  long action_cost(int target_action, int source_action) const override { return inner_->action_cost(target_action, source_action); }
  double fitness(const IntertaskMapping& mapping) override {
    stop_.check();
    return inner_->fitness(mapping);
  }
  long fitness_cost(const IntertaskMapping& mapping) const override { return inner_->fitness_cost(mapping); }
  std::vector<double> fitness_batch(const std::vector<IntertaskMapping>& mappings) override {
    stop_.check();
    return inner_->fitness_batch(mappings);
  }

 private:
  std::unique_ptr<MappingFitness> inner_;
  const StopFlag& stop_;
};

// work(stop) on another thread, the GIL released; called with the GIL held. Returns what the
// work returns, rethrows what it throws, or raises the exception of a Python signal handler
// (KeyboardInterrupt) that ran meanwhile.
template <class Result>
Result run_interruptibly(const std::function<Result(const StopFlag&)>& work) {
  constexpr auto kPoll = std::chrono::milliseconds(50);
  StopFlag stop;
  std::future<Result> done = std::async(std::launch::async, [&] { return work(stop); });
  std::optional<pybind11::error_already_set> signalled;
  {
    pybind11::gil_scoped_release release;
    while (!signalled && done.wait_for(kPoll) != std::future_status::ready) {
      pybind11::gil_scoped_acquire acquire;
      if (PyErr_CheckSignals() != 0) {
        signalled.emplace();  // takes the pending exception
        stop.stop();
      }
    }
    done.wait();  // a stopped work ends at its next check
  }
  if (signalled) {
    try {
      done.get();
    } catch (...) {  // Stopped, or whatever else it ended with: the signal's exception wins
    }
    throw *signalled;
  }
  return done.get();
}

}  // namespace game::python
