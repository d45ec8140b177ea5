#include "experiments/runner/mountain_car_config.h"

#include <fmt/format.h>

#include "envs/registry.h"
#include "util/config_reader.h"
#include "experiments/runner/shared_config_keys.h"
#include "rl/learning_defaults.h"
#include "search/game_search.h"
#include "util/errors.h"

namespace game {

SarsaSettings mc3d_sarsa_defaults() { return learning_defaults(make_environment("mc3d")->spec()).sarsa; }

namespace {

void read_transfer_sarsa(const nlohmann::json& value, const std::string& origin, SarsaSettings& s) {
  ConfigReader r(value, origin, "transfer_sarsa.");
  r.read("alpha", s.alpha);
  r.read("lambda", s.lambda);
  r.read("epsilon", s.epsilon);
  r.refuse_unknown();
  try {
    s.validate();
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: transfer_sarsa: {}", origin, e.what()));
  }
}

SarsaGrid read_tuning(const nlohmann::json& value, const std::string& origin) {
  SarsaGrid g;
  ConfigReader r(value, origin, "tuning.");
  r.read("alpha", g.alpha, 0.0, 1e3);
  r.read("lambda", g.lambda, 0.0, 1.0);
  r.read("epsilon", g.epsilon, 0.0, 1.0);
  r.read("seeds", g.seeds, 1, 10'000);
  r.read("episodes", g.episodes, 1, 10'000'000);
  r.refuse_unknown();
  g.validate(origin, mc3d_sarsa_defaults());
  return g;
}

// The paper's searchers (Table I, H1-H4), then the two beyond it (issue 12).
SearcherSettings default_searchers() {
  return {{"game", GameSettings{}.to_json()},
          {"rmhc", nlohmann::json::object()},
          {"master", nlohmann::json::object()},
          {"exact-actions", nlohmann::json::object()},
          {"map-elites", nlohmann::json::object()}};
}

nlohmann::json sarsa_json(const SarsaSettings& s) { return {{"alpha", s.alpha}, {"lambda", s.lambda}, {"epsilon", s.epsilon}}; }

}  // namespace

MountainCarExperimentConfig::MountainCarExperimentConfig() : searchers(default_searchers()) {}

MountainCarExperimentConfig MountainCarExperimentConfig::from_json(const nlohmann::json& j, const std::string& origin) {
  MountainCarExperimentConfig c;
  ConfigReader r(j, origin);
  if (j.is_object() && j.contains("game"))
    r.fail("game", "moved into \"searchers\": {\"game\": {...}, \"rmhc\": {}, \"master\": {}} (experiments/mountain_car.json)");
  r.read("seed", c.seed);
  r.read("source_episodes", c.source_episodes, 1, 10'000'000);
  r.read("target_exploration_episodes", c.target_exploration_episodes, 1, 10'000'000);
  read_shared_keys(r, c, {"game", "rmhc", "master"});
  r.read("transfer_trials", c.transfer_trials, 1, 100'000);
  r.read("threshold_steps", c.threshold_steps, 1.0, 1e9);
  r.read("threshold_window", c.threshold_window, 1, 1'000'000);
  r.read("max_episodes", c.max_episodes, 1, 10'000'000);
  // The threshold is the mean of a window of episodes: a window longer than the cap is never
  // full, so every agent would "never reach" it.
  if (c.threshold_window > c.max_episodes)
    r.fail("threshold_window", fmt::format("{} is more than max_episodes {}: no window is ever full", c.threshold_window, c.max_episodes));
  r.read("curve_episodes", c.curve_episodes, 0, c.max_episodes);
  if (const auto& sarsa = r.raw("transfer_sarsa"); !sarsa.is_null()) read_transfer_sarsa(sarsa, origin, c.transfer_sarsa);
  if (const auto& tuning = r.raw("tuning"); j.contains("tuning")) {
    if (tuning.is_null())
      c.tuning.reset();
    else
      c.tuning = read_tuning(tuning, origin);
  }
  r.refuse_unknown();
  return c;
}

nlohmann::json MountainCarExperimentConfig::to_json() const {
  nlohmann::json tuning_json = nullptr;
  if (tuning)
    tuning_json = {
        {"alpha", tuning->alpha}, {"lambda", tuning->lambda}, {"epsilon", tuning->epsilon}, {"seeds", tuning->seeds}, {"episodes", tuning->episodes}};
  return {{"seed", seed},
          {"source_episodes", source_episodes},
          {"target_exploration_episodes", target_exploration_episodes},
          {"folds", folds},
          {"test_fraction", test_fraction},
          {"grid", grid_json},
          {"search_trials", search_trials},
          {"search_fes", search_fes},
          {"searchers", searchers_json(searchers)},
          {"transfer_trials", transfer_trials},
          {"threshold_steps", threshold_steps},
          {"threshold_window", threshold_window},
          {"curve_episodes", curve_episodes},
          {"max_episodes", max_episodes},
          {"transfer_sarsa", sarsa_json(transfer_sarsa)},
          {"tuning", tuning_json}};
}

}  // namespace game
