// gamerl._mapping.ModelBundle: the target task's transition networks in Python, trained from a
// Dataset by the grid search and training kernel `game models train` runs (the same seed gives
// the same networks), loaded from a bundle file (checked as the CLI checks one, its code never
// run: models/bank_file.h) or written to one. Training releases the GIL, shows the CLI's
// progress line on stderr, and stops at Ctrl-C (python/interruptible.h).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <ATen/Parallel.h>
#include <torch/torch.h>

#include <cstring>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "game/cli.h"
#include "game/training_progress.h"
#include "models/bank_file.h"
#include "models/transition_trainer.h"
#include "python/handles.h"
#include "python/interruptible.h"
#include "python/json_bridge.h"
#include "python/module_parts.h"
#include "python/task_dict.h"
#include "util/errors.h"

namespace py = pybind11;

namespace game::python {

namespace {

// LibTorch's thread count for the calling thread (the trainer's workers), put back on leaving.
class ThreadCount {
 public:
  explicit ThreadCount(int threads) : before_(at::get_num_threads()) { at::set_num_threads(threads); }
  ~ThreadCount() { at::set_num_threads(before_); }
  ThreadCount(const ThreadCount&) = delete;
  ThreadCount& operator=(const ThreadCount&) = delete;

 private:
  int before_;
};

BundleHandle train(const DatasetHandle& dataset, const py::object& grid, int folds, int threads, std::uint64_t seed, bool progress) {
  TrainerOptions options;
  if (!grid.is_none()) options.grid = grid_from_json(from_python(grid), "grid");
  options.folds = folds;
  options.seed = seed;
  const int workers = cli::resolve_threads(threads);
  TrainedBank trained = run_interruptibly<TrainedBank>([&](const StopFlag& stop) {
    const ThreadCount count(workers);  // the trainer runs as many fits side by side as this thread's count
    std::optional<cli::TrainingProgress> line;
    if (progress) line.emplace(dataset.data->task.name);
    try {
      TrainedBank t = train_transition_bank(*dataset.data, options, [&](const std::string& stage, double done) {
        stop.check();
        if (line) line->update(stage, done);
      });
      if (line) line->finish(t.networks.size());
      return t;
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: {}", dataset.origin, e.what()));
    }
  });
  trained.report["data"] = dataset.origin;
  return {std::make_shared<const LoadedBank>(LoadedBank{std::move(trained.bank), std::move(trained.report)}), "train_models(" + dataset.origin + ")"};
}

// Scaled states [B, m] -> every network's scaled prediction [v, B, m], as the bundle's forward().
py::array_t<float> predict(const BundleHandle& b, const py::array_t<float, py::array::c_style | py::array::forcecast>& states) {
  const TransitionBank& bank = b.models->bank;
  if (states.ndim() != 2 || states.shape(1) != bank.num_state_variables())
    throw InputError(fmt::format("predict: states have shape [{}], expected [B, {}] (scaled states of task '{}')",
                                 fmt::join(std::vector<py::ssize_t>(states.shape(), states.shape() + states.ndim()), ", "),
                                 bank.num_state_variables(), bank.task().name));
  const torch::Tensor input = torch::from_blob(const_cast<float*>(states.data()), {states.shape(0), states.shape(1)}, torch::kFloat32);
  torch::Tensor out;
  {
    py::gil_scoped_release release;
    torch::NoGradGuard no_grad;
    out = bank.predict(input).contiguous();
  }
  py::array_t<float> result({out.size(0), out.size(1), out.size(2)});
  std::memcpy(result.mutable_data(), out.data_ptr<float>(), static_cast<std::size_t>(out.numel()) * sizeof(float));
  return result;
}

}  // namespace

void bind_models(py::module_& m) {
  py::class_<BundleHandle>(m, "ModelBundle")
      .def_static("train", &train, py::arg("dataset"), py::arg("grid"), py::arg("folds"), py::arg("threads"), py::arg("seed"), py::arg("progress"))
      .def_static(
          "load",
          [](const std::string& path) {
            return BundleHandle{std::make_shared<const LoadedBank>(load_bank(path)), path};
          },
          py::arg("path"), py::call_guard<py::gil_scoped_release>())
      .def(
          "save", [](const BundleHandle& b, const std::string& path) { save_bank(path, b.models->bank, b.models->report); }, py::arg("path"),
          py::call_guard<py::gil_scoped_release>())
      .def_property_readonly("task", [](const BundleHandle& b) { return task_dict(b.models->bank.task()); })
      .def_property_readonly("report", [](const BundleHandle& b) { return to_python(b.models->report); })
      .def_readonly("origin", &BundleHandle::origin)
      .def("predict", &predict, py::arg("states"));
}

}  // namespace game::python
