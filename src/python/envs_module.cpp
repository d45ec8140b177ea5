// gamerl._envs: the environments for Python, without LibTorch (so `import gamerl` is quick).
// An MDP task steps through the Environment interface (StepEnv); any task runs as its decision
// process (DecisionTask, decision_task.h), a family's own class beside where its Python env shows
// more. The Python package (gamerl/*.py) wraps these in Gymnasium's and PettingZoo's conventions. Observations come back as float64 NumPy arrays.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "envs/registry.h"
#include "python/decision_task.h"
#include "python/errors.h"
#include "python/keepaway_binding.h"
#include "python/one_thread_at_a_time.h"
#include "python/task_dict.h"
#include "rl/episode_runner.h"
#include "util/errors.h"
#include "util/random.h"

namespace py = pybind11;

namespace game::python {

namespace {

// One step-based environment (any MDP task).
class StepEnv {
 public:
  StepEnv(const std::string& name, int max_steps) : env_(make_environment(name, EnvironmentOptions{max_steps})) {}

  py::dict spec() const { return task_dict(env_->spec()); }
  py::array_t<double> reset(std::uint64_t seed) {
    const auto claim = in_use_.claim();
    const auto observation = to_array(env_->reset(seed));
    started();
    return observation;
  }
  py::array_t<double> reset_to(const std::vector<double>& state) {
    const auto claim = in_use_.claim();
    const auto observation = to_array(env_->reset_to(state));
    started();
    return observation;
  }
  py::tuple step(std::int64_t action) {
    const auto claim = in_use_.claim();
    check_running(running_, ever_reset_);
    env_->step_into(checked_action(action), result_);
    running_ = !(result_.terminated || result_.truncated);
    return py::make_tuple(to_array(result_.observation), result_.reward, result_.terminated, result_.truncated);
  }
  // Runs `actions` in turn until they run out or the episode ends; the arrays hold the steps
  // taken. Every action is checked as step checks it before any is taken. With `autoreset`, an
  // ended episode restarts from the start distribution and the actions go on: the k-th restart
  // of the call starts episode `episode` + k, seeded derive_seed(reset_seed, kEpisodeStream,
  // episode + k) as reset() numbers episodes, so consecutive calls go on with the sequence.
  py::tuple step_many(const py::array_t<std::int64_t, py::array::c_style>& actions, bool autoreset, std::uint64_t reset_seed, std::uint64_t episode) {
    const auto claim = in_use_.claim();
    check_running(running_, ever_reset_);
    const auto n = static_cast<std::size_t>(actions.size());
    const std::int64_t* a = actions.data();
    for (std::size_t i = 0; i < n; ++i) checked_action(a[i], i);
    const auto v = static_cast<std::size_t>(env_->num_state_variables());
    py::array_t<double> observations({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(v)});
    py::array_t<double> rewards(static_cast<py::ssize_t>(n));
    py::array_t<bool> terminated(static_cast<py::ssize_t>(n)), truncated(static_cast<py::ssize_t>(n));
    double* obs = observations.mutable_data();
    double* rew = rewards.mutable_data();
    bool* term = terminated.mutable_data();
    bool* trunc = truncated.mutable_data();
    std::size_t taken = 0;
    {
      py::gil_scoped_release release;
      for (; taken < n; ++taken) {
        env_->step_into(static_cast<int>(a[taken]), result_);
        std::copy(result_.observation.begin(), result_.observation.end(), obs + taken * v);
        rew[taken] = result_.reward;
        term[taken] = result_.terminated;
        trunc[taken] = result_.truncated;
        if (result_.terminated || result_.truncated) {
          if (!autoreset) {
            ++taken;
            running_ = false;
            break;
          }
          env_->reset(derive_seed(reset_seed, kEpisodeStream, ++episode));
        }
      }
    }
    observations.resize({static_cast<py::ssize_t>(taken), static_cast<py::ssize_t>(v)});
    rewards.resize({static_cast<py::ssize_t>(taken)});
    terminated.resize({static_cast<py::ssize_t>(taken)});
    truncated.resize({static_cast<py::ssize_t>(taken)});
    return py::make_tuple(observations, rewards, terminated, truncated);
  }

 private:
  // The action as an int, or InputError (ValueError) as the env itself words it; `index` names
  // its place in a step_many array.
  int checked_action(std::int64_t action, std::optional<std::size_t> index = std::nullopt) const {
    if (action >= 0 && action < env_->num_actions()) return static_cast<int>(action);
    throw InputError(fmt::format("{}: action {} out of range 0..{}{}", env_->spec().name, action, env_->num_actions() - 1,
                                 index ? fmt::format(" (actions[{}])", *index) : ""));
  }
  void started() { running_ = ever_reset_ = true; }

  std::unique_ptr<Environment> env_;
  StepResult result_;
  bool ever_reset_ = false, running_ = false;
  OneThreadAtATime in_use_{not_thread_safe("step")};
};

// A fixed policy of the task's family (TaskFamily::fixed_policies), seeded as `game env
// rollout` seeds it.
class FixedDecider {
 public:
  FixedDecider(const std::string& name, const DecisionTask& task, std::uint64_t seed)
      : task_(task), policy_(task_family(task.process().spec().name).fixed_policy(name, task.process(), seed)) {}
  // A policy may read the env's world (the hand-coded keepers do), so a choice claims the env
  // as its methods do.
  int choose(int decider, const std::vector<double>& state, long time) {
    const auto claim = task_.in_use().claim();
    return policy_->choose(decider, state, time);
  }

 private:
  const DecisionTask& task_;  // kept alive by the binding (py::keep_alive)
  std::unique_ptr<DecisionPolicy> policy_;
};

}  // namespace

}  // namespace game::python

PYBIND11_MODULE(_envs, m) {
  using namespace game::python;
  m.doc() = "GAME's environments, every registered task family's, for the gamerl package";
  register_error_translators();

  py::class_<StepEnv>(m, "StepEnv")
      .def(py::init<const std::string&, int>(), py::arg("name"), py::arg("max_steps") = 5000)
      .def("spec", &StepEnv::spec)
      .def("reset", &StepEnv::reset, py::arg("seed"))
      .def("reset_to", &StepEnv::reset_to, py::arg("state"))
      .def("step", &StepEnv::step, py::arg("action"))
      .def("step_many", &StepEnv::step_many, py::arg("actions"), py::arg("autoreset") = false, py::arg("reset_seed") = 0, py::arg("episode") = 0);

  py::class_<DecisionTask>(m, "DecisionTask")
      .def(py::init<const std::string&>(), py::arg("name"))
      .def("spec", &DecisionTask::spec)
      .def_property_readonly("deciders", &DecisionTask::deciders)
      .def_property_readonly("reward_per_step", &DecisionTask::reward_per_step)
      .def("reset", &DecisionTask::reset, py::arg("seed"))
      .def("act", &DecisionTask::act, py::arg("action"))
      .def_property_readonly("done", &DecisionTask::done)
      .def_property_readonly("truncated", &DecisionTask::truncated)
      .def_property_readonly("decider", &DecisionTask::decider)
      .def_property_readonly("time", &DecisionTask::time)
      .def("state_of", &DecisionTask::state_of, py::arg("decider"))
      .def("fixed_policies", &DecisionTask::fixed_policies);

  bind_keepaway(m);  // a family's own class, for its own env (gamerl/keepaway.py)

  py::class_<FixedDecider>(m, "FixedDecider")
      .def(py::init<const std::string&, const DecisionTask&, std::uint64_t>(), py::arg("name"), py::arg("task"), py::arg("seed"), py::keep_alive<1, 3>())
      .def("choose", &FixedDecider::choose, py::arg("decider"), py::arg("state"), py::arg("time"));

  m.def("task_kind", [](const std::string& name) { return std::string(game::task_family(name).kind()); }, py::arg("name"),
        "'mdp' or 'smdp': whether gamerl.make gives a Gymnasium or a PettingZoo AEC env");
  m.def("family_of", [](const std::string& name) { return game::task_family(name).help_names().front(); }, py::arg("name"),
        "The task's family, by its first name pattern (`game env info`'s families): what a family's own env class registers under");
  m.def("derive_seed", &game::derive_seed, py::arg("base"), py::arg("stream"), py::arg("index") = 0,
        "The project's seed derivation, as the CLI derives episode and agent seeds");
  m.attr("EPISODE_STREAM") = game::kEpisodeStream;
  m.attr("AGENT_STREAM") = game::kAgentStream;
  m.def("environment_names", &game::environment_names);
  m.def(
      "check_task", [](const py::dict& task) { return task_dict(task_from_dict(task)); }, py::arg("task"),
      "The task {name, variables, actions} as a file would carry it, checked as a file's is (ValueError if no learner can use it)");
}
