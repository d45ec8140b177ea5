// gamerl._mapping: the mapping tools for Python (LibTorch inside, so it loads only when asked
// for): datasets and models bundles (dataset_bindings.cpp, models_bindings.cpp), and a mapping
// problem of a source dataset and a target models bundle: the fitness of a mapping, its per-pair
// breakdown, and the searches, returning what `game fitness` and `game evolve` print and write.
// The GIL is released while the C++ works; a search stops at Ctrl-C (python/interruptible.h).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <memory>

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "fitness/mapped_fitness.h"
#include "fitness/mapping_problem.h"
#include "fitness/search_trials.h"
#include "mapping/intertask_mapping.h"
#include "python/errors.h"
#include "python/handles.h"
#include "python/interruptible.h"
#include "python/json_bridge.h"
#include "python/module_parts.h"
#include "python/numpy_views.h"
#include "python/one_thread_at_a_time.h"
#include "python/task_dict.h"
#include "search/searcher_factory.h"

namespace py = pybind11;

namespace game::python {

namespace {

class Problem {
 public:
  Problem(const BundleHandle& models, const DatasetHandle& source)
      : models_(models), source_(source), fitness_(std::make_unique<MappedFitness>(models_.models->bank, *source_.data)) {
    check_mapping_pair(source_.data->task, models_.models->bank.task(), source_.origin, models_.origin);
  }

  const TaskSpec& source_task() const { return source_.data->task; }
  const TaskSpec& target_task() const { return models_.models->bank.task(); }
  IntertaskMapping parse(const std::string& text) const { return parse_mapping(text, source_task(), target_task()); }

  double fitness(const std::string& mapping, bool cached) {
    const IntertaskMapping m = parse(mapping);
    const auto claim = in_use_.claim();
    py::gil_scoped_release release;
    return cached ? fitness_->fitness(m) : fitness_->fitness_uncached(m);
  }
  py::object report(const std::string& mapping) {
    const IntertaskMapping m = parse(mapping);
    const auto claim = in_use_.claim();
    nlohmann::json j;
    {
      py::gil_scoped_release release;
      j = {{"fitness", fitness_->fitness(m)},
           {"mapping", mapping_names_json(m, source_task(), target_task())},
           {"genes", m.id()},
           {"pairs", pairs_json(*fitness_, m)}};
    }
    return to_python(j);
  }
  py::object pairs(const std::string& mapping) {
    const IntertaskMapping m = parse(mapping);
    const auto claim = in_use_.claim();
    nlohmann::json j;
    {
      py::gil_scoped_release release;
      j = pairs_json(*fitness_, m);
    }
    return to_python(j);
  }
  py::object evolve(const std::string& algorithm, const py::object& settings, long fes, int trials, std::uint64_t seed) {
    if (fes < 1) throw InputError(fmt::format("fes must be >= 1, got {}", fes));
    if (trials < 1) throw InputError(fmt::format("trials must be >= 1, got {}", trials));
    refuse_oversized_search(trials, fes, "evolve", "lower fes or trials");  // before the searcher is made
    const auto searcher = make_searcher(algorithm, settings.is_none() ? nlohmann::json::object() : from_python(settings));
    const TransitionBank& bank = models_.models->bank;
    const TransitionDataset& source = *source_.data;
    nlohmann::json result = run_interruptibly<nlohmann::json>([&](const StopFlag& stop) {
      const FitnessFactory make_fitness = [&] { return std::make_unique<StoppableFitness>(std::make_unique<MappedFitness>(bank, source), stop); };
      return run_search_trials(*searcher, make_fitness, source.task, bank.task(), trials, fes, seed);
    });
    result["models"] = models_.origin;
    result["source"] = source_.origin;
    return to_python(result);
  }

  // Seconds per uncached fitness call measured inside C++, for the Python overhead benchmark.
  double seconds_per_fitness(const std::string& mapping, int repeats) {
    const IntertaskMapping m = parse(mapping);
    const auto claim = in_use_.claim();
    py::gil_scoped_release release;
    const auto start = std::chrono::steady_clock::now();
    double sink = 0;
    for (int r = 0; r < repeats; ++r) sink += fitness_->fitness_uncached(m);
    const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
    return sink > -1 ? took.count() / repeats : 0.0;
  }

  // The source dataset's arrays as read-only NumPy views on its memory (no copies), alive with this object.
  py::array source_array(const std::string& which, const py::object& self) { return dataset_array(*source_.data, which, self); }

 private:
  BundleHandle models_;
  DatasetHandle source_;
  std::unique_ptr<MappedFitness> fitness_;  // one cache, used by one thread at a time (evolve makes its own)
  OneThreadAtATime in_use_{"this mapping problem is being used by another thread; its fitness cache is not thread-safe: give each thread its own"};
};

}  // namespace

}  // namespace game::python

PYBIND11_MODULE(_mapping, m) {
  using namespace game::python;
  m.doc() = "GAME's mapping tools (fitness, searches) for the gamerl package";
  register_error_translators();
  bind_datasets(m);
  bind_models(m);
  py::class_<Problem>(m, "Problem")
      .def(py::init<const BundleHandle&, const DatasetHandle&>(), py::arg("models"), py::arg("source"), py::keep_alive<1, 2>(),
           py::keep_alive<1, 3>())
      .def_property_readonly("source_task", [](const Problem& p) { return task_dict(p.source_task()); })
      .def_property_readonly("target_task", [](const Problem& p) { return task_dict(p.target_task()); })
      .def("fitness", &Problem::fitness, py::arg("mapping"), py::arg("cached") = true)
      .def("report", &Problem::report, py::arg("mapping"))
      .def("pairs", &Problem::pairs, py::arg("mapping"))
      .def("evolve", &Problem::evolve, py::arg("algorithm"), py::arg("settings") = py::none(), py::arg("fes") = 240, py::arg("trials") = 1,
           py::arg("seed") = 1)
      .def("seconds_per_fitness", &Problem::seconds_per_fitness, py::arg("mapping"), py::arg("repeats") = 10)
      .def(
          "source_array", [](py::object self, const std::string& which) { return self.cast<Problem&>().source_array(which, self); },
          py::arg("which"));
}
