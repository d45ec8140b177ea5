#include "experiments/runner/keepaway_config.h"

#include <fmt/format.h>

#include "envs/keepaway/keepaway_config.h"
#include "envs/registry.h"
#include "util/config_reader.h"
#include "experiments/runner/searcher_config.h"
#include "experiments/runner/shared_config_keys.h"
#include "search/game_search.h"
#include "search/master_search.h"
#include "transfer/cmac_weight_transfer.h"

namespace game {

namespace {

// MASTER's cost as the paper counts it: every state mapping times every action pair.
void refuse_master(const KeepawayExperimentConfig& c, const std::string& origin) {
  const MappingSpace space = MappingSpace::between(task_spec(c.source_env), task_spec(c.target_env));
  throw InputError(
      fmt::format("{}: searchers: MASTER cannot run on {} -> {}: {} x {} x {}^{} = {:.3g} single action evaluations "
                  "(the space holds {}^{} x {}^{} mappings); remove 'master'",
                  origin, c.source_env, c.target_env, space.target_actions, space.source_actions, space.source_variables, space.target_variables,
                  MasterSearch::count(space), space.source_variables, space.target_variables, space.source_actions, space.target_actions));
}

// The networks' grid: the authors' whole 4v3 grid (their search script's hidden layers,
// activations and learning rates, ANCHORS "Keepaway search script"; epochs 10, 30, 60 for
// their 1000 iterations), 216 settings x 76 networks: about 204 s on 2 cores since the models
// have their own training kernel (docs/results.md), so the sixth of it used before is no
// longer needed.
nlohmann::json default_grid() {
  return nlohmann::json::parse(R"({"hidden_layers": [[20], [40], [60], [20, 20], [40, 40], [60, 60]],
                                   "activations": ["logistic", "tanh", "relu"], "learning_rates": [0.001, 0.01, 0.1, 0.2],
                                   "epochs": [10, 30, 60]})");
}

}  // namespace

KeepawayExperimentConfig::KeepawayExperimentConfig()
    : grid(grid_from_json(default_grid(), "the Keepaway default grid")),
      grid_json(default_grid()),
      // GAME at the paper's settings and GAME-RMHC; exact-actions at about GAME-RMHC's
      // network-tuple cost (667 state mappings, 3 source actions each, against 2000 FEs:
      // measured 2.69e9 against 2.74e9 tuples), and MAP-Elites at the same FEs.
      searchers{{"game", GameSettings{100, 0.8, 0.04, CrossoverKind::Fusion, 10, 5}.to_json()},  // the paper's Keepaway GAME
                {"rmhc", nlohmann::json::object()},
                {"exact-actions", {{"search", "rmhc"}, {"fes", 667}}},
                {"map-elites", nlohmann::json::object()}} {}

KeepawayExperimentConfig KeepawayExperimentConfig::from_json(const nlohmann::json& j, const std::string& origin) {
  KeepawayExperimentConfig c;
  ConfigReader r(j, origin);
  r.read("seed", c.seed);
  r.read("source_env", c.source_env, {});
  r.read("target_env", c.target_env, {});
  r.read("source_hours", c.source_hours, 1e-3, 1e4);
  r.read("transition", c.transition, {"cycle", "decision"});
  r.read("shared_weights", c.shared_weights);
  r.read("target_episodes", c.target_episodes, 1, 10'000'000);
  read_shared_keys(r, c, {"game", "rmhc"});
  r.read("trial_agents", c.trial_agents);
  r.read("transfer_trials", c.transfer_trials, 1, 100'000);
  r.read("threshold_seconds", c.threshold_seconds, 0.0, 1e6);
  r.read("threshold_window", c.threshold_window, 1, 10'000'000);
  r.read("max_hours", c.max_hours, 1e-3, 1e5);
  r.read("weight_scale", c.weight_scale, 0.0, 1e3);
  r.read("cmac_transfer", c.cmac_transfer, cmac_transfer_names());
  r.read("curve_step_hours", c.curve_step_hours, 1e-4, 1e3);
  r.refuse_unknown();
  for (const std::string& env : {c.source_env, c.target_env})
    if (!keepaway::is_keepaway_name(env)) throw InputError(fmt::format("{}: '{}' is not a Keepaway task", origin, env));
  for (const auto& [name, settings] : c.searchers)
    if (name == "master") refuse_master(c, origin);
  return c;
}

nlohmann::json KeepawayExperimentConfig::to_json() const {
  return {{"seed", seed},
          {"source_env", source_env},
          {"target_env", target_env},
          {"source_hours", source_hours},
          {"transition", transition},
          {"shared_weights", shared_weights},
          {"target_episodes", target_episodes},
          {"folds", folds},
          {"test_fraction", test_fraction},
          {"grid", grid_json},
          {"search_trials", search_trials},
          {"search_fes", search_fes},
          {"searchers", searchers_json(searchers)},
          {"trial_agents", trial_agents},
          {"transfer_trials", transfer_trials},
          {"threshold_seconds", threshold_seconds},
          {"threshold_window", threshold_window},
          {"max_hours", max_hours},
          {"weight_scale", weight_scale},
          {"cmac_transfer", cmac_transfer},
          {"curve_step_hours", curve_step_hours}};
}

}  // namespace game
