#pragma once
// A dataset of transitions (s, a, r, s', terminated, duration) of one task, in raw units, as
// the paper's D_source and D_target. The duration is the transition's length in the task's base
// steps: 1 for an MDP step, the cycles between a keeper's decisions for Keepaway's SMDP
// transitions, 1 for its per-cycle ones. Plain C++ (the file format and the tensor view live in
// dataset_file.h and dataset_tensors.h, on the torch side).

#include <cstdint>
#include <string>
#include <vector>

#include "envs/environment.h"

namespace game {

// The longest one transition may last, in base steps (a Keepaway decision lasts a few cycles; a
// billion steps is no task's): sums of durations stay far from overflow.
inline constexpr std::int64_t kMaxDuration = 1'000'000'000;

struct TransitionDataset {
  TaskSpec task;
  std::uint64_t seed = 0;
  std::string collection;  // how it was collected: "random", "train", "agent"
  long episodes = 0;

  // Row-major [size() x m] for the two state arrays.
  std::vector<float> states;
  std::vector<std::int64_t> actions;
  std::vector<float> rewards;
  std::vector<float> next_states;
  std::vector<std::uint8_t> terminated;
  std::vector<std::int64_t> durations;
  // How the rows were cut: "decision" (from a decision to the same decider's next) or "cycle"
  // (one base step of the decider in control; for an MDP the two are the same).
  std::string transition = "decision";

  std::size_t size() const { return actions.size(); }
  int num_state_variables() const { return task.num_state_variables(); }
  float state(std::size_t row, int j) const { return states[row * static_cast<std::size_t>(num_state_variables()) + static_cast<std::size_t>(j)]; }
  float next_state(std::size_t row, int j) const {
    return next_states[row * static_cast<std::size_t>(num_state_variables()) + static_cast<std::size_t>(j)];
  }

  void add(const std::vector<double>& state, int action, double reward, const std::vector<double>& next_state, bool terminal,
           std::int64_t duration = 1);
  // Tuples per action.
  std::vector<long> action_counts() const;

  // Throws IoError naming `origin`, the field and the row when a shape, an action or a value
  // (NaN, infinite) is wrong. Loaders call it; so can anyone who builds a dataset by hand.
  void validate(const std::string& origin) const;
};

// An upper bound on the memory `tuples` tuples of `state_variables` variables take while a
// dataset is made and saved: held as vectors, as tensors and as the file's bytes
// (util/memory_budget.h refuses counts past the machine's memory with it).
inline long double dataset_bytes_bound(long double tuples, std::size_t state_variables) {
  return tuples * 3.0L * (2.0L * sizeof(float) * static_cast<long double>(state_variables) + sizeof(std::int64_t) * 2 + sizeof(float) + 1);
}

}  // namespace game
