// Keepaway's binding in the _envs module: its decision process with what KeepawayEnv
// (gamerl/keepaway.py) shows beside.

#include "python/keepaway_binding.h"

#include "envs/keepaway/keepaway_config.h"
#include "envs/keepaway/keepaway_decision_process.h"
#include "python/decision_task.h"

namespace game::python {

namespace {

// Keepaway's decision process with what its env shows beside: the field, the players and the
// ball for rendering, how the episode ended, and the noise and time limit as make() sets them.
class Keepaway final : public DecisionTask {
 public:
  Keepaway(const std::string& name, bool noise, double max_episode_seconds)
      : DecisionTask(std::make_unique<keepaway::KeepawayDecisionProcess>(config(name, noise, max_episode_seconds)), "Keepaway"),
        task_(static_cast<keepaway::KeepawayDecisionProcess&>(*process_).smdp()) {}

  int keepers() const { return task_.config().keepers; }
  int takers() const { return task_.config().takers; }
  double field_size() const { return task_.config().field_size; }
  std::string end() const {
    const auto claim = in_use_.claim();
    return episode_end_name(task_.end());
  }
  double seconds() const {
    const auto claim = in_use_.claim();
    return task_.seconds();
  }
  // Positions [N + M + 1, 2] (keepers, takers, the ball) and facings [N + M], for rendering.
  py::tuple snapshot() const {
    const auto claim = in_use_.claim();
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

 private:
  static keepaway::KeepawayConfig config(const std::string& name, bool noise, double max_episode_seconds) {
    keepaway::KeepawayConfig c = keepaway::parse_keepaway_name(name);
    c.noise = noise;
    c.max_episode_seconds = max_episode_seconds;
    c.validate();
    return c;
  }
  keepaway::KeepawaySmdp& task_;
};

}  // namespace

void bind_keepaway(py::module_& m) {
  py::class_<Keepaway, DecisionTask>(m, "Keepaway")
      .def(py::init<const std::string&, bool, double>(), py::arg("name"), py::arg("noise") = true, py::arg("max_episode_seconds") = 600.0)
      .def_property_readonly("keepers", &Keepaway::keepers)
      .def_property_readonly("takers", &Keepaway::takers)
      .def_property_readonly("field_size", &Keepaway::field_size)
      .def_property_readonly("end", &Keepaway::end)
      .def_property_readonly("seconds", &Keepaway::seconds)
      .def("snapshot", &Keepaway::snapshot);
}

}  // namespace game::python
