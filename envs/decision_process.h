#pragma once
// One decision process for MDPs and SMDPs, after OpenSpiel's single State interface for
// turn-based and simultaneous games: who decides now, the state from the decider's view, the
// action, and how many base steps ran until the next decision (one step of an MDP; simulated
// cycles in Keepaway, where only a keeper with the ball decides). Mountain Car and Keepaway
// both implement it (envs/mdp_decision_process.h, envs/keepaway/keepaway_decision_process.h)
// and `make_decision_process` makes any registered task by name (envs/registry.h).
//
// Both tasks reward time at a constant rate per base step (Mountain Car -1 a step, Keepaway +1
// a cycle, the keepers' time in possession), so a decider's reward for a decision is that rate
// times the base steps until its own next decision (or the end).

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "envs/environment.h"

namespace game {

// One base step of a decider in control, as the keepaway framework's data miner records it:
// the state from the controlling decider's view before and after the step, and the action it
// carried out (for an MDP, every step).
struct BaseStepTransition {
  int decider = 0;
  const std::vector<double>* state = nullptr;
  int action = 0;
  const std::vector<double>* next_state = nullptr;
  bool terminated = false;  // the episode ended in a terminal state with this step
};
using BaseStepObserver = std::function<void(const BaseStepTransition&)>;

class DecisionProcess {
 public:
  virtual ~DecisionProcess() = default;

  virtual const TaskSpec& spec() const = 0;
  // "mdp" or "smdp", and what a base step is ("step", "cycle") and lasts in seconds (0: not
  // simulated time).
  virtual const char* kind() const = 0;
  virtual const char* time_unit() const = 0;
  virtual double seconds_per_step() const = 0;
  virtual double reward_per_step() const = 0;
  virtual int num_deciders() const = 0;

  // Starts an episode drawn with `seed` and runs to its first decision.
  virtual void reset(std::uint64_t seed) = 0;
  virtual bool done() const = 0;
  // Ended by the time limit rather than in a terminal state (only meaningful once done()).
  virtual bool truncated() const = 0;
  // The decider now (0 for an MDP); -1 once done.
  virtual int decider() const = 0;
  // The state from the decider's view, in raw units.
  virtual const std::vector<double>& state() const = 0;
  // The state from `decider`'s view now, in raw units (at the end of an episode too).
  virtual void observe(int decider, std::vector<double>& out) const = 0;
  // Carries out the decider's action and runs to the next decision or the end. Throws
  // InputError for an action out of range or an episode that is over.
  virtual void act(int action) = 0;
  // Base steps since reset.
  virtual long time() const = 0;

  // Called for every base step in which a decider was in control (see BaseStepTransition).
  virtual void set_base_step_observer(BaseStepObserver observer) = 0;
};

// What decides in a decision process: one object for every decider (a learning policy keeps
// per-decider bookkeeping).
class DecisionPolicy {
 public:
  virtual ~DecisionPolicy() = default;
  virtual void begin_episode() {}
  // `decider` decides at base step `time`: returns an action index.
  virtual int choose(int decider, const std::vector<double>& state, long time) = 0;
  // The episode ended at base step `time`; `truncated`: cut off by the time limit, not in a
  // terminal state (a learner then must not treat the last state as terminal).
  virtual void end_episode(long time, bool truncated) { (void)time, (void)truncated; }
};

struct DecisionEpisode {
  long time = 0;         // base steps
  double seconds = 0.0;  // simulated time (0 where a base step is not simulated time)
  long decisions = 0;
  bool truncated = false;
};

// One episode from process.reset(seed), every decision by `policy`: the policy's episode begins
// before the reset and ends with the process's time and whether the time limit cut it off.
DecisionEpisode run_decision_episode(DecisionProcess& process, DecisionPolicy& policy, std::uint64_t seed);

}  // namespace game
