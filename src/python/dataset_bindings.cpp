// gamerl._mapping.Dataset: a transition dataset in Python, from arrays (checked as `game data
// import` checks an .npz: data/dataset_arrays.h), from a .pt file, or written to one.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "data/dataset_arrays.h"
#include "data/dataset_file.h"
#include "python/handles.h"
#include "python/module_parts.h"
#include "python/numpy_views.h"
#include "python/task_dict.h"

namespace py = pybind11;

namespace game::python {

namespace {

// The NumPy array as raw bytes, its type named as NumPy names it ('<f4', '|O', ...): whatever it
// is, dataset_from_arrays judges it, so Python and the CLI refuse the same input alike. Object
// arrays are refused there by their type, before their data (pointers) is touched.
ArrayView array_view(const py::array& a, const char* name) {
  if (!(a.flags() & py::array::c_style)) throw InputError(std::string("'") + name + "' is not a C-order array");
  ArrayView view{py::str(a.dtype().attr("str")).cast<std::string>(), {}, a.data()};
  for (py::ssize_t d = 0; d < a.ndim(); ++d) view.shape.push_back(a.shape(d));
  return view;
}

DatasetHandle from_arrays(const py::dict& task, const py::array& states, const py::array& actions, const py::array& next_states,
                          const std::optional<py::array>& rewards, const std::optional<py::array>& terminated, const std::string& origin,
                          const std::string& collection, long episodes, std::uint64_t seed) {
  TransitionArrays arrays{array_view(states, "states"), array_view(actions, "actions"), array_view(next_states, "next_states"), std::nullopt,
                          std::nullopt};
  if (rewards) arrays.rewards = array_view(*rewards, "rewards");
  if (terminated) arrays.terminated = array_view(*terminated, "terminated");
  TransitionDataset data = dataset_from_arrays(task_from_dict(task), arrays, origin);
  data.collection = collection;
  data.episodes = episodes;
  data.seed = seed;
  return {std::make_shared<const TransitionDataset>(std::move(data)), origin};
}

}  // namespace

void bind_datasets(py::module_& m) {
  py::class_<DatasetHandle>(m, "Dataset")
      .def_static("from_arrays", &from_arrays, py::arg("task"), py::arg("states"), py::arg("actions"), py::arg("next_states"), py::arg("rewards"),
                  py::arg("terminated"), py::arg("origin"), py::arg("collection") = "arrays", py::arg("episodes") = 0, py::arg("seed") = 0)
      .def_static(
          "load",
          [](const std::string& path) {
            return DatasetHandle{std::make_shared<const TransitionDataset>(load_dataset(path)), path};
          },
          py::arg("path"), py::call_guard<py::gil_scoped_release>())
      .def(
          "save", [](const DatasetHandle& d, const std::string& path) { save_dataset(path, *d.data); }, py::arg("path"),
          py::call_guard<py::gil_scoped_release>())
      .def_property_readonly("task", [](const DatasetHandle& d) { return task_dict(d.data->task); })
      .def_readonly("origin", &DatasetHandle::origin)
      .def_property_readonly("collection", [](const DatasetHandle& d) { return d.data->collection; })
      .def_property_readonly("episodes", [](const DatasetHandle& d) { return d.data->episodes; })
      .def_property_readonly("seed", [](const DatasetHandle& d) { return d.data->seed; })
      .def_property_readonly("transition", [](const DatasetHandle& d) { return d.data->transition; })
      .def("__len__", [](const DatasetHandle& d) { return d.data->size(); })
      .def(
          "array", [](py::object self, const std::string& which) { return dataset_array(*self.cast<const DatasetHandle&>().data, which, self); },
          py::arg("which"));
}

}  // namespace game::python
