// gamerl._mapping: the mapping tools for Python (LibTorch inside, so it loads only when asked
// for): a source dataset and a target models bundle, the fitness of a mapping, its per-pair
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
#include "python/interruptible.h"
#include "python/one_thread_at_a_time.h"
#include "python/task_dict.h"
#include "search/searcher_factory.h"

namespace py = pybind11;

namespace game::python {

namespace {

// JSON to Python through its text: the dicts are small next to the work that made them.
py::object to_python(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

// allow_nan=False: NaN and inf are no JSON (Python's dumps would write them, nlohmann refuse them).
nlohmann::json from_python(const py::object& o) {
  return nlohmann::json::parse(py::module_::import("json").attr("dumps")(o, py::arg("allow_nan") = false).cast<std::string>());
}

// A read-only view of `shape` at `data`, alive with `owner`: a write through a view would
// change the dataset under the fitness and its cache.
template <class T>
py::array read_only_view(std::vector<py::ssize_t> shape, const T* data, const py::object& owner) {
  py::array_t<T> view(std::move(shape), data, owner);
  view.attr("setflags")(py::arg("write") = false);
  return std::move(view);
}

class Problem {
 public:
  Problem(const std::string& models_path, const std::string& source_path)
      : problem_(std::make_unique<MappingProblem>(load_mapping_problem(models_path, source_path))),
        fitness_(std::make_unique<MappedFitness>(problem_->models.bank, problem_->source)),
        models_path_(models_path),
        source_path_(source_path) {}

  const TaskSpec& source_task() const { return problem_->source.task; }
  const TaskSpec& target_task() const { return problem_->models.bank.task(); }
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
    const auto searcher = make_searcher(algorithm, settings.is_none() ? nlohmann::json::object() : from_python(settings));
    const TransitionBank& bank = problem_->models.bank;
    const TransitionDataset& source = problem_->source;
    nlohmann::json result = run_interruptibly<nlohmann::json>([&](const StopFlag& stop) {
      const FitnessFactory make_fitness = [&] { return std::make_unique<StoppableFitness>(std::make_unique<MappedFitness>(bank, source), stop); };
      return run_search_trials(*searcher, make_fitness, source.task, bank.task(), trials, fes, seed);
    });
    result["models"] = models_path_;
    result["source"] = source_path_;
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

  // The dataset's arrays as read-only NumPy views on its memory (no copies), alive with this object.
  py::array source_array(const std::string& which, const py::object& self) {
    const TransitionDataset& d = problem_->source;
    const auto rows = static_cast<py::ssize_t>(d.size());
    const auto cols = static_cast<py::ssize_t>(d.num_state_variables());
    if (which == "states") return read_only_view({rows, cols}, d.states.data(), self);
    if (which == "next_states") return read_only_view({rows, cols}, d.next_states.data(), self);
    if (which == "actions") return read_only_view({rows}, d.actions.data(), self);
    if (which == "rewards") return read_only_view({rows}, d.rewards.data(), self);
    if (which == "durations") return read_only_view({rows}, d.durations.data(), self);
    return read_only_view({rows}, d.terminated.data(), self);
  }

 private:
  std::unique_ptr<MappingProblem> problem_;
  std::unique_ptr<MappedFitness> fitness_;  // one cache, used by one thread at a time (evolve makes its own)
  std::string models_path_, source_path_;
  OneThreadAtATime in_use_{"this mapping problem is being used by another thread; its fitness cache is not thread-safe: give each thread its own"};
};

}  // namespace

}  // namespace game::python

PYBIND11_MODULE(_mapping, m) {
  using namespace game::python;
  m.doc() = "GAME's mapping tools (fitness, searches) for the gamerl package";
  register_error_translators();
  py::class_<Problem>(m, "Problem")
      .def(py::init<const std::string&, const std::string&>(), py::arg("models"), py::arg("source"), py::call_guard<py::gil_scoped_release>())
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
