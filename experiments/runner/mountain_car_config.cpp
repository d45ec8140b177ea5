#include "experiments/runner/mountain_car_config.h"

#include <fmt/format.h>

#include "envs/registry.h"
#include "rl/learning_defaults.h"
#include "util/errors.h"

namespace game {

SarsaSettings mc3d_sarsa_defaults() { return learning_defaults(make_environment("mc3d")->spec()).sarsa; }

namespace {

void read_transfer_sarsa(const nlohmann::json& value, const std::string& origin, SarsaSettings& s) {
  if (!value.is_object()) throw InputError(fmt::format("{}: transfer_sarsa must be an object, got {}", origin, value.dump()));
  for (const auto& [k, v] : value.items()) {
    if (k == "alpha")
      s.alpha = v.get<double>();
    else if (k == "lambda")
      s.lambda = v.get<double>();
    else if (k == "epsilon")
      s.epsilon = v.get<double>();
    else
      throw InputError(fmt::format("{}: unknown key 'transfer_sarsa.{}' (known: alpha, lambda, epsilon)", origin, k));
  }
  try {
    s.validate();
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: transfer_sarsa: {}", origin, e.what()));
  }
}

SarsaGrid read_tuning(const nlohmann::json& value, const std::string& origin) {
  if (!value.is_object()) throw InputError(fmt::format("{}: tuning must be an object or null, got {}", origin, value.dump()));
  SarsaGrid g;
  for (const auto& [k, v] : value.items()) {
    if (k == "alpha")
      g.alpha = v.get<std::vector<double>>();
    else if (k == "lambda")
      g.lambda = v.get<std::vector<double>>();
    else if (k == "epsilon")
      g.epsilon = v.get<std::vector<double>>();
    else if (k == "seeds")
      g.seeds = v.get<int>();
    else if (k == "episodes")
      g.episodes = v.get<int>();
    else
      throw InputError(fmt::format("{}: unknown key 'tuning.{}' (known: alpha, lambda, epsilon, seeds, episodes)", origin, k));
  }
  g.validate(origin, mc3d_sarsa_defaults());
  return g;
}

nlohmann::json sarsa_json(const SarsaSettings& s) { return {{"alpha", s.alpha}, {"lambda", s.lambda}, {"epsilon", s.epsilon}}; }

}  // namespace

MountainCarExperimentConfig MountainCarExperimentConfig::from_json(const nlohmann::json& j, const std::string& origin) {
  if (!j.is_object()) throw InputError(fmt::format("{}: the config is a JSON object", origin));
  MountainCarExperimentConfig c;
  for (const auto& [key, value] : j.items()) {
    try {
      if (key == "seed")
        c.seed = value.get<std::uint64_t>();
      else if (key == "source_episodes")
        c.source_episodes = value.get<int>();
      else if (key == "target_exploration_episodes")
        c.target_exploration_episodes = value.get<int>();
      else if (key == "folds")
        c.folds = value.get<int>();
      else if (key == "test_fraction")
        c.test_fraction = value.get<double>();
      else if (key == "grid") {
        c.grid = grid_from_json(value, origin + ": grid");
        c.grid_json = value;
      } else if (key == "search_trials")
        c.search_trials = value.get<int>();
      else if (key == "search_fes")
        c.search_fes = value.get<long>();
      else if (key == "game")
        c.game = GameSettings::from_json(value, origin, c.game);
      else if (key == "transfer_trials")
        c.transfer_trials = value.get<int>();
      else if (key == "threshold_steps")
        c.threshold_steps = value.get<double>();
      else if (key == "threshold_window")
        c.threshold_window = value.get<int>();
      else if (key == "curve_episodes")
        c.curve_episodes = value.get<int>();
      else if (key == "max_episodes")
        c.max_episodes = value.get<int>();
      else if (key == "transfer_sarsa")
        read_transfer_sarsa(value, origin, c.transfer_sarsa);
      else if (key == "tuning") {
        if (value.is_null())
          c.tuning.reset();
        else
          c.tuning = read_tuning(value, origin);
      } else
        throw InputError(fmt::format("{}: unknown key '{}'", origin, key));
    } catch (const nlohmann::json::exception&) {
      throw InputError(fmt::format("{}: key '{}' has the wrong type: {}", origin, key, value.dump()));
    }
  }
  auto positive = [&](const char* key, double v) {
    if (!(v >= 1)) throw InputError(fmt::format("{}: {} must be >= 1, got {}", origin, key, v));
  };
  positive("source_episodes", c.source_episodes);
  positive("target_exploration_episodes", c.target_exploration_episodes);
  positive("search_trials", c.search_trials);
  positive("search_fes", static_cast<double>(c.search_fes));
  positive("transfer_trials", c.transfer_trials);
  positive("threshold_window", c.threshold_window);
  positive("max_episodes", c.max_episodes);
  if (c.curve_episodes < 0 || c.curve_episodes > c.max_episodes)
    throw InputError(fmt::format("{}: curve_episodes must be in 0..max_episodes, got {}", origin, c.curve_episodes));
  GameSearch check(c.game);  // validates the GA settings
  (void)check;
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
          {"game", GameSearch(game).settings_json()},
          {"transfer_trials", transfer_trials},
          {"threshold_steps", threshold_steps},
          {"threshold_window", threshold_window},
          {"curve_episodes", curve_episodes},
          {"max_episodes", max_episodes},
          {"transfer_sarsa", sarsa_json(transfer_sarsa)},
          {"tuning", tuning_json}};
}

}  // namespace game
