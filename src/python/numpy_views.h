#pragma once
// A dataset's arrays as read-only NumPy views on its memory (no copies), alive with `owner`: a
// write through a view would change the dataset under a fitness and its cache.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "data/transition_dataset.h"
#include "util/errors.h"

namespace game::python {

template <class T>
pybind11::array read_only_view(std::vector<pybind11::ssize_t> shape, const T* data, const pybind11::object& owner) {
  pybind11::array_t<T> view(std::move(shape), data, owner);
  view.attr("setflags")(pybind11::arg("write") = false);
  return std::move(view);
}

inline constexpr const char* kDatasetArrays = "states, actions, rewards, next_states, terminated, durations";

// `which` of states, actions, rewards, next_states, terminated, durations; InputError otherwise.
inline pybind11::array dataset_array(const TransitionDataset& d, const std::string& which, const pybind11::object& owner) {
  const auto rows = static_cast<pybind11::ssize_t>(d.size());
  const auto cols = static_cast<pybind11::ssize_t>(d.num_state_variables());
  if (which == "states") return read_only_view({rows, cols}, d.states.data(), owner);
  if (which == "next_states") return read_only_view({rows, cols}, d.next_states.data(), owner);
  if (which == "actions") return read_only_view({rows}, d.actions.data(), owner);
  if (which == "rewards") return read_only_view({rows}, d.rewards.data(), owner);
  if (which == "durations") return read_only_view({rows}, d.durations.data(), owner);
  if (which == "terminated") return read_only_view({rows}, reinterpret_cast<const bool*>(d.terminated.data()), owner);
  throw InputError("unknown array '" + which + "' (known: " + kDatasetArrays + ")");
}

}  // namespace game::python
