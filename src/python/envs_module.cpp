// gamerl._envs: the environments for Python, without LibTorch (so `import gamerl` is quick).
// Mountain Car steps through the Environment interface; Keepaway is the multi-keeper SMDP, in
// which only a keeper with the ball decides. The Python package (gamerl/*.py) wraps these in
// Gymnasium's and PettingZoo's conventions. Observations come back as float64 NumPy arrays.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <fmt/format.h>

#include "envs/keepaway/keepaway_config.h"
#include "envs/keepaway/keeper_policy.h"
#include "envs/registry.h"
#include "python/errors.h"
#include "python/task_dict.h"
#include "rl/episode_runner.h"
#include "util/errors.h"
#include "util/random.h"

namespace py = pybind11;

namespace game::python {

namespace {

py::array_t<double> to_array(const std::vector<double>& values) {
  return py::array_t<double>(static_cast<py::ssize_t>(values.size()), values.data());
}

// One step-based environment (Mountain Car).
class StepEnv {
 public:
  StepEnv(const std::string& name, int max_steps) : env_(make_environment(name, EnvironmentOptions{max_steps})) {}

  py::dict spec() const { return task_dict(env_->spec()); }
  py::array_t<double> reset(std::uint64_t seed) { return to_array(env_->reset(seed)); }
  py::array_t<double> reset_to(const std::vector<double>& state) { return to_array(env_->reset_to(state)); }
  py::tuple step(int action) {
    env_->step_into(action, result_);
    return py::make_tuple(to_array(result_.observation), result_.reward, result_.terminated, result_.truncated);
  }
  // Runs `actions` in turn until they run out or the episode ends; the arrays hold the steps
  // taken. With `autoreset`, an ended episode restarts from the start distribution (seed
  // derive_seed(reset_seed, kEpisodeStream, k) for the k-th restart) and the actions go on.
  py::tuple step_many(const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& actions, bool autoreset, std::uint64_t reset_seed) {
    const auto n = static_cast<std::size_t>(actions.size());
    const auto v = static_cast<std::size_t>(env_->num_state_variables());
    py::array_t<double> observations({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(v)});
    py::array_t<double> rewards(static_cast<py::ssize_t>(n));
    py::array_t<bool> terminated(static_cast<py::ssize_t>(n)), truncated(static_cast<py::ssize_t>(n));
    const std::int64_t* a = actions.data();
    double* obs = observations.mutable_data();
    double* rew = rewards.mutable_data();
    bool* term = terminated.mutable_data();
    bool* trunc = truncated.mutable_data();
    std::size_t taken = 0;
    std::uint64_t episode = 0;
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
  std::unique_ptr<Environment> env_;
  StepResult result_;
};

// Keepaway as the SMDP: decider(), state() from its view, act(action).
class Keepaway {
 public:
  Keepaway(const std::string& name, bool noise, double max_episode_seconds) : task_(config(name, noise, max_episode_seconds)) {}

  py::dict spec() const { return task_dict(task_.spec()); }
  int keepers() const { return task_.config().keepers; }
  int takers() const { return task_.config().takers; }
  double field_size() const { return task_.config().field_size; }
  void reset(std::uint64_t seed) { task_.reset(seed); }
  void act(int action) { task_.act(action); }
  bool done() const { return task_.done(); }
  std::string end() const { return episode_end_name(task_.end()); }
  int decider() const { return task_.decider(); }
  py::array_t<double> state() const { return to_array(task_.state()); }
  std::vector<int> teammates() const { return task_.teammates(); }
  long cycle() const { return task_.cycle(); }
  double seconds() const { return task_.seconds(); }
  // Positions [N + M + 1, 2] (keepers, takers, the ball) and facings [N + M], for rendering.
  py::tuple snapshot() const {
    const auto& w = task_.world();
    const auto players = static_cast<py::ssize_t>(w.num_players());
    py::array_t<double> positions({players + 1, static_cast<py::ssize_t>(2)});
    py::array_t<double> facings(players);
    auto p = positions.mutable_unchecked<2>();
    auto f = facings.mutable_unchecked<1>();
    for (py::ssize_t i = 0; i < players; ++i) {
      p(i, 0) = w.player(static_cast<int>(i)).position.x;
      p(i, 1) = w.player(static_cast<int>(i)).position.y;
      f(i) = w.player(static_cast<int>(i)).facing;
    }
    p(players, 0) = w.ball().position.x;
    p(players, 1) = w.ball().position.y;
    return py::make_tuple(positions, facings);
  }
  const keepaway::KeepawaySmdp& task() const { return task_; }

 private:
  static keepaway::KeepawayConfig config(const std::string& name, bool noise, double max_episode_seconds) {
    keepaway::KeepawayConfig c = keepaway::parse_keepaway_name(name);
    c.noise = noise;
    c.max_episode_seconds = max_episode_seconds;
    c.validate();
    return c;
  }
  keepaway::KeepawaySmdp task_;
};

// The CLI's fixed keepers ("random", "hold", "handcoded"), seeded as `game env rollout` seeds them.
class FixedKeeper {
 public:
  FixedKeeper(const std::string& name, const Keepaway& task, std::uint64_t seed) : policy_(keepaway::make_fixed_policy(name, task.task(), seed)) {}
  int choose(int keeper, const std::vector<double>& state, long cycle) { return policy_->choose(keeper, state, cycle); }

 private:
  std::unique_ptr<keepaway::KeeperPolicy> policy_;
};

}  // namespace

}  // namespace game::python

PYBIND11_MODULE(_envs, m) {
  using namespace game::python;
  m.doc() = "GAME's environments (Mountain Car, Keepaway) for the gamerl package";
  register_error_translators();

  py::class_<StepEnv>(m, "StepEnv")
      .def(py::init<const std::string&, int>(), py::arg("name"), py::arg("max_steps") = 5000)
      .def("spec", &StepEnv::spec)
      .def("reset", &StepEnv::reset, py::arg("seed"))
      .def("reset_to", &StepEnv::reset_to, py::arg("state"))
      .def("step", &StepEnv::step, py::arg("action"))
      .def("step_many", &StepEnv::step_many, py::arg("actions"), py::arg("autoreset") = false, py::arg("reset_seed") = 0);

  py::class_<Keepaway>(m, "Keepaway")
      .def(py::init<const std::string&, bool, double>(), py::arg("name"), py::arg("noise") = true, py::arg("max_episode_seconds") = 600.0)
      .def("spec", &Keepaway::spec)
      .def_property_readonly("keepers", &Keepaway::keepers)
      .def_property_readonly("takers", &Keepaway::takers)
      .def_property_readonly("field_size", &Keepaway::field_size)
      .def("reset", &Keepaway::reset, py::arg("seed"))
      .def("act", &Keepaway::act, py::arg("action"), py::call_guard<py::gil_scoped_release>())
      .def_property_readonly("done", &Keepaway::done)
      .def_property_readonly("end", &Keepaway::end)
      .def_property_readonly("decider", &Keepaway::decider)
      .def("state", &Keepaway::state)
      .def("teammates", &Keepaway::teammates)
      .def_property_readonly("cycle", &Keepaway::cycle)
      .def_property_readonly("seconds", &Keepaway::seconds)
      .def("snapshot", &Keepaway::snapshot);

  py::class_<FixedKeeper>(m, "FixedKeeper")
      .def(py::init<const std::string&, const Keepaway&, std::uint64_t>(), py::arg("name"), py::arg("task"), py::arg("seed"))
      .def("choose", &FixedKeeper::choose, py::arg("keeper"), py::arg("state"), py::arg("cycle"));

  m.def("derive_seed", &game::derive_seed, py::arg("base"), py::arg("stream"), py::arg("index") = 0,
        "The project's seed derivation, as the CLI derives episode and agent seeds");
  m.attr("EPISODE_STREAM") = game::kEpisodeStream;
  m.attr("AGENT_STREAM") = game::kAgentStream;
  m.def("environment_names", &game::environment_names);
}
