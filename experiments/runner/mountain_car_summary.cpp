// The Mountain Car summary (MountainCarDomain::summarize): Table I, the transfer agents' times
// to threshold in environment steps, their curve shapes, the rank-sum tests and H1-H5.

#include <algorithm>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "experiments/runner/mountain_car_domain.h"
#include "experiments/runner/search_summary.h"
#include "experiments/runner/transfer_tests.h"
#include "stats/curve_shape.h"
#include "stats/summary.h"

namespace game {

namespace {

// Time to threshold in environment steps (the steps of every episode until the moving
// average first reaches the threshold): episodes alone saturate at the window size once
// transfer makes the first episodes short. A trial that never reaches it counts with all of
// its steps (a lower bound) and is reported apart.
TimesByAgent times_to_threshold(const std::vector<TransferAgent>& agents, const TrialFiles& trials) {
  TimesByAgent times;
  for (std::size_t a = 0; a < agents.size(); ++a)
    for (const auto& j : trials[a]) times[agents[a].name].push_back(j["steps_to_threshold"].get<double>());
  return times;
}

// H3-H5 through the rank-sum tests; H1 and H2 from Table I.
Hypotheses hypotheses(const nlohmann::json& table, double master_score, const std::vector<TransferAgent>& agents, const TimesByAgent& times) {
  TransferTests tests(times);
  bool h3 = true, h4 = true;
  for (std::size_t a = 1; a < agents.size(); ++a)
    h3 &= tests.test("H3", agents[a].name, "no-transfer", "faster than no transfer")["a_faster_significantly"].get<bool>();
  // H4 in the paper's words: GAME's agent takes at most as long as MASTER's, and GAME-RMHC's at
  // least as long as either (neither claim refuted by a significant difference the other way).
  // Where GAME and GAME-RMHC share an agent, that pair is one sample and is not tested.
  const std::string game_agent = agent_of(agents, "game").name, rmhc_agent = agent_of(agents, "rmhc").name,
                    master_agent = agent_of(agents, "master").name;
  std::vector<std::string> h4_evidence;
  h4 &= tests.claim("H4", game_agent, master_agent, "GAME's agent takes at most as long as MASTER's", "a_slower_significantly", "steps", h4_evidence);
  if (rmhc_agent != game_agent)
    h4 &= tests.claim("H4", rmhc_agent, game_agent, "GAME-RMHC's agent takes at least as long as GAME's", "a_faster_significantly", "steps",
                      h4_evidence);
  else
    h4_evidence.push_back("GAME-RMHC's agent takes at least as long as GAME's: the same mapping, one agent");
  h4 &= tests.claim("H4", rmhc_agent, master_agent, "GAME-RMHC's agent takes at least as long as MASTER's", "a_faster_significantly", "steps",
                    h4_evidence);
  // Beside the paper: each found mapping against the hand-coded one, which the paper found first.
  for (std::size_t a = 2; a < agents.size(); ++a)
    tests.test("vs hand-coded", agents[a].name, "hand-coded", "beside the paper: the hand-coded mapping came first");
  const nlohmann::json &game = table_row(table, "game"), &rmhc = table_row(table, "rmhc"), &master = table_row(table, "master");
  const double game_best = game["best_fitness"], master_assembled = master["best_fitness"];
  const double hand_fitness = agents[1].fitness;
  const double game_fes = game["mean_fes_to_best"], rmhc_fes = rmhc["mean_fes_to_best"], master_fes = master["mean_fes_to_best"];
  const bool h1 = game_best >= master_score - 1e-12 && game_best >= hand_fitness;
  const bool h2 = game_fes < master_fes && rmhc_fes < master_fes;
  nlohmann::json rows = {
      {{"id", "H1"},
       {"claim", "GAME finds a mapping at least as fit (offline) as MASTER's score and the hand-coded mapping"},
       {"supported", h1},
       {"evidence", fmt::format("best fitness: GAME {:.6f}, MASTER's score (mean of its single action mappings, as the paper reports it) {:.6f}, "
                                "MASTER's assembled mapping {:.6f}, hand-coded {:.6f}",
                                game_best, master_score, master_assembled, hand_fitness)}},
      {{"id", "H2"},
       {"claim", "GAME and GAME-RMHC find their best mapping with fewer FEs than MASTER"},
       {"supported", h2},
       {"evidence", fmt::format("mean FEs to best: GAME {:.1f}, RMHC {:.1f}, MASTER {:.1f}", game_fes, rmhc_fes, master_fes)}},
      {{"id", "H3"},
       {"claim", "every transfer agent reaches the threshold sooner than no transfer (rank-sum p < 0.05)"},
       {"supported", h3},
       {"evidence", "see the H3 rows of the tests"}},
      {{"id", "H4"},
       {"claim",
        "GAME's agent takes at most as long as MASTER's, and GAME-RMHC's at least as long as either "
        "(no significant difference the other way, rank-sum p < 0.05)"},
       {"supported", h4},
       {"evidence", fmt::format("{}", fmt::join(h4_evidence, "; "))}},
      // H5: does the offline fitness order the mappings as their transfer benefit does? (Q-value
      // reuse agents only: the blend's transfer is not its mapping's.)
      h5_row(agents, times, "q-value reuse", "Q-value reuse mappings")};
  return {rows, tests.rows()};
}

}  // namespace

// The mean curve over the episodes every trial ran, and whether it keeps falling.
nlohmann::json MountainCarDomain::curve_shapes(const std::vector<nlohmann::json>& trials) const {
  std::vector<std::vector<int>> curves;
  for (const auto& j : trials) curves.push_back(j["steps"].get<std::vector<int>>());
  std::size_t length = curves.front().size();
  for (const auto& c : curves) length = std::min(length, c.size());
  std::vector<double> mean_curve(length, 0.0);
  for (const auto& c : curves)
    for (std::size_t i = 0; i < length; ++i) mean_curve[i] += c[i] / static_cast<double>(curves.size());
  nlohmann::json shapes = nlohmann::json::array();
  for (std::size_t horizon : {std::size_t{100}, static_cast<std::size_t>(config_.curve_episodes)}) {
    const auto window = static_cast<std::size_t>(config_.threshold_window);
    if (std::min(horizon, length) < window || (!shapes.empty() && shapes.back()["episodes"] == std::min(horizon, length) / window * window)) continue;
    const CurveShape shape = curve_shape(mean_curve, window, horizon);
    shapes.push_back({{"episodes", shape.episodes},
                      {"block", shape.block},
                      {"first", shape.first},
                      {"last", shape.last},
                      {"worst", shape.worst},
                      {"worst_block", shape.worst_block},
                      {"falls", shape.falls}});
  }
  return shapes;
}

nlohmann::json MountainCarDomain::transfer_rows(const ExperimentData& data, const std::vector<TransferAgent>& agents,
                                                const TrialFiles& trials) const {
  const TaskSpec& source_task = data.source.task;
  const TaskSpec& target_task = data.models.bank.task();
  nlohmann::json rows = nlohmann::json::array();
  for (std::size_t a = 0; a < agents.size(); ++a) {
    const TransferAgent& agent = agents[a];
    const Learner& learner = learners_[a];
    std::vector<double> steps, episodes;
    int never = 0;
    for (const auto& j : trials[a]) {
      steps.push_back(j["steps_to_threshold"].get<double>());
      if (j["episodes_to_threshold"].is_null())
        ++never;
      else
        episodes.push_back(j["episodes_to_threshold"].get<double>());
    }
    const SampleSummary e = game::summarize(episodes);
    nlohmann::json row = {{"agent", agent.name},
                          {"method", agent.method},
                          {"mapping", agent.mapping ? nlohmann::json(describe(*agent.mapping, source_task, target_task)) : nlohmann::json(nullptr)},
                          {"genes", agent.mapping ? nlohmann::json(agent.mapping->id()) : nlohmann::json(nullptr)},
                          {"blend_weights", learner.blend},
                          {"offline_fitness", agent.mapping ? nlohmann::json(agent.fitness) : nlohmann::json(nullptr)},
                          {"found_by", agent.found_by},
                          {"sarsa", agent.settings["sarsa"]},
                          {"tuning", learner.tuning.is_null() ? nlohmann::json(nullptr) : learner.tuning["table"]},
                          {"tuning_best", learner.tuning.is_null() ? nlohmann::json(nullptr) : learner.tuning["best_sarsa"]},
                          {"curve_shape", curve_shapes(trials[a])},
                          {"trials", config_.transfer_trials},
                          {"never_reached", never},
                          {"mean_episodes", e.mean},
                          {"median_episodes", e.median}};
    row.update(time_summary(steps, "steps"));
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json MountainCarDomain::summarize(const ExperimentData& data, const std::vector<TransferAgent>& agents, const TrialFiles& trials) const {
  nlohmann::json table = search_table(data);
  // MASTER's score as the paper reports it: the mean of its best state mapping's single action
  // scores, beside the fitness of the mapping it assembles from them.
  const double master_score = best_trial(data.searches.at("master"))["mean_action_score"].get<double>();
  nlohmann::json& master = table_row(table, "master");
  master["master_score"] = master_score;
  master["assembled_fitness"] = master["best_fitness"];
  const Hypotheses h = hypotheses(table, master_score, agents, times_to_threshold(agents, trials));
  return {{"experiment", name()},
          {"config", config_.to_json()},
          {"hand_coded_fitness", agents[1].fitness},
          {"master_score", master_score},
          {"table1", table},
          {"transfer", transfer_rows(data, agents, trials)},
          {"tests", h.tests},
          {"hypotheses", h.rows},
          {"source_episodes_offset", config_.source_episodes}};
}

}  // namespace game
