// The Keepaway summary (KeepawayDomain::summarize): Table II beside the paper's (3v2 -> 4v3 only), the transfer
// agents' times to threshold in simulated hours with jump starts and mean curves (Figure 4),
// the rank-sum tests and H1-H5 in the paper's words. MASTER cannot run here, so the parts of
// H1, H2 and H4 that name it compare with its count instead, or are said to be untestable.

#include <algorithm>
#include <map>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "envs/keepaway/keepaway_config.h"
#include "experiments/runner/keepaway_domain.h"
#include "experiments/runner/search_objectives.h"
#include "experiments/runner/search_summary.h"
#include "experiments/runner/transfer_tests.h"
#include "search/master_search.h"
#include "stats/summary.h"

namespace game {

namespace {

// Table II of the paper (Section V-B): best fitness range over trials, mean FEs and
// comparisons to the best.
const nlohmann::json& paper_table2() {
  static const nlohmann::json paper = {
      {"game", {{"best_fitness_min", 0.99862}, {"best_fitness_max", 0.99886}, {"mean_fes_to_best", 1840.0}, {"mean_comparisons_to_best", 62438.8}}},
      {"rmhc", {{"best_fitness_min", 0.99879}, {"best_fitness_max", 0.99910}, {"mean_fes_to_best", 1783.9}, {"mean_comparisons_to_best", 3567.8}}}};
  return paper;
}
constexpr double kPaperHandCodedFitness = 0.99427;

// Whether the run is the paper's 3 vs 2 -> 4 vs 3 (any field or perception): the paper's
// figures stand beside no other pair's (a 5v4 -> 7v6 run would be read against 4v3's).
bool is_paper_pair(const std::string& source_env, const std::string& target_env) {
  const keepaway::KeepawayConfig from = keepaway::parse_keepaway_name(source_env), to = keepaway::parse_keepaway_name(target_env);
  return from.keepers == 3 && from.takers == 2 && to.keepers == 4 && to.takers == 3;
}

int distinct_source_actions(const IntertaskMapping& m) { return static_cast<int>(std::set<int>(m.action.begin(), m.action.end()).size()); }

// Table II: the generic rows with each searcher's range, network-tuple cost, best mapping by
// name and its number of distinct source actions, beside the paper's figures.
nlohmann::json table2(const ExperimentData& data, bool paper_pair) {
  nlohmann::json table = search_table(data);
  for (auto& row : table) {
    const std::string name = row["algorithm"];
    const nlohmann::json& search = data.searches.at(name);
    std::vector<double> best, tuples;
    for (const auto& t : search["trials"]) {
      best.push_back(paper_fitness(t));  // each trial's best by its objective, as the paper's fitness
      tuples.push_back(t.value("network_tuples_to_best", 0.0));
    }
    const nlohmann::json& top = best_trial(search);
    const IntertaskMapping mapping = mapping_of(top);
    row.update({{"best_fitness_min", *std::min_element(best.begin(), best.end())},
                {"best_fitness_mean", summarize(best).mean},
                {"best_fitness_max", *std::max_element(best.begin(), best.end())},
                {"mean_network_tuples_to_best", summarize(tuples).mean},
                {"best_mapping", top["description"]},
                {"best_genes", mapping.id()},
                {"distinct_source_actions", distinct_source_actions(mapping)},
                {"paper", paper_pair && paper_table2().contains(name) ? paper_table2()[name] : nlohmann::json(nullptr)}});
  }
  return table;
}

TimesByAgent hours_to_threshold(const std::vector<TransferAgent>& agents, const TrialFiles& trials) {
  TimesByAgent times;
  for (std::size_t a = 0; a < agents.size(); ++a)
    for (const auto& j : trials[a]) times[agents[a].name].push_back(j["hours"].get<double>());
  return times;
}

// The mean over trials of the windowed episode length at each sampled hour; a trial that
// stopped at the threshold keeps its last value (it learned; its curve would stay about there).
nlohmann::json mean_curve(const std::vector<nlohmann::json>& trials) {
  std::vector<double> hours;
  for (const auto& t : trials) {
    const auto h = t["curve_hours"].get<std::vector<double>>();
    if (h.size() > hours.size()) hours = h;
  }
  std::vector<double> mean(hours.size(), 0.0);
  for (const auto& t : trials) {
    const auto s = t["curve_seconds"].get<std::vector<double>>();
    for (std::size_t i = 0; i < hours.size(); ++i) mean[i] += (s.empty() ? 0.0 : s[std::min(i, s.size() - 1)]) / static_cast<double>(trials.size());
  }
  return {{"hours", hours}, {"mean_seconds", mean}};
}

nlohmann::json transfer_rows(const ExperimentData& data, const std::vector<TransferAgent>& agents, const TrialFiles& trials) {
  const TaskSpec& source = data.source.task;
  const TaskSpec& target = data.models.bank.task();
  nlohmann::json rows = nlohmann::json::array();
  for (std::size_t a = 0; a < agents.size(); ++a) {
    const TransferAgent& agent = agents[a];
    std::vector<double> hours, jump, final_window;
    int never = 0;
    for (const auto& j : trials[a]) {
      hours.push_back(j["hours"].get<double>());
      never += j["hours_to_threshold"].is_null();
      jump.push_back(j["jump_start_seconds"].get<double>());
      final_window.push_back(j["final_window_seconds"].get<double>());
    }
    nlohmann::json row = {
        {"agent", agent.name},
        {"method", agent.method},
        {"mapping", agent.mapping ? nlohmann::json(describe(*agent.mapping, source, target)) : nlohmann::json(nullptr)},
        {"genes", agent.mapping ? nlohmann::json(agent.mapping->id()) : nlohmann::json(nullptr)},
        {"trial_genes", agent.by_trial() ? agent.trial_mapping_ids() : nlohmann::json(nullptr)},  // transfer trial k: trial_genes[k mod size]
        {"distinct_source_actions", agent.mapping ? nlohmann::json(distinct_source_actions(*agent.mapping)) : nlohmann::json(nullptr)},
        {"offline_fitness", agent.mapping || agent.by_trial() ? nlohmann::json(agent.fitness) : nlohmann::json(nullptr)},
        {"found_by", agent.found_by},
        {"trials", trials[a].size()},
        {"never_reached", never},
        {"mean_jump_start_seconds", summarize(jump).mean},
        {"mean_final_window_seconds", summarize(final_window).mean},
        {"curve", mean_curve(trials[a])}};
    row.update(time_summary(hours, "hours"));
    rows.push_back(row);
  }
  return rows;
}

// H3 and H4 judged on the searchers' agents over their trials' mappings ("NAME-trials", trial k
// through search trial k's best), when the run has them; `faster` holds each agent's H3 test.
void add_trial_agent_hypotheses(nlohmann::json& rows, TransferTests& tests, const std::vector<TransferAgent>& agents,
                                const std::map<std::string, bool>& faster) {
  bool h3 = true, any = false, game = false, rmhc = false;
  for (const TransferAgent& a : agents) {
    if (!a.by_trial()) continue;
    any = true;
    h3 &= faster.at(a.name);
    game |= a.name == "game-trials";
    rmhc |= a.name == "rmhc-trials";
  }
  if (!any) return;
  std::vector<std::string> h4_evidence;
  const bool h4 = !(game && rmhc) || tests.claim("H4", "rmhc-trials", "game-trials", "GAME-RMHC's trials' mappings take at least as long as GAME's",
                                                 "a_faster_significantly", "hours", h4_evidence);
  rows.push_back({{"id", "H3 (trials)"},
                  {"claim", "every searcher's agent over its trials' mappings (transfer trial k: search trial k's best) reaches the threshold "
                            "sooner than no transfer (rank-sum p < 0.05)"},
                  {"supported", h3},
                  {"evidence", "see the H3 rows of the NAME-trials agents"}});
  rows.push_back({{"id", "H4 (trials)"},
                  {"claim", "over their trials' mappings, GAME-RMHC's agent takes at least as long as GAME's (no significant difference "
                            "the other way, rank-sum p < 0.05)"},
                  {"supported", h4},
                  {"evidence", h4_evidence.empty() ? std::string("GAME's or GAME-RMHC's trials agent is not in this run")
                                                   : fmt::format("{}", fmt::join(h4_evidence, "; "))}});
}

Hypotheses hypotheses(const ExperimentData& data, const nlohmann::json& table, const std::vector<TransferAgent>& agents, const TimesByAgent& times) {
  TransferTests tests(times);
  auto row_of = [&](const std::string& name) -> const nlohmann::json* {
    for (const auto& r : table)
      if (r["algorithm"] == name) return &r;
    return nullptr;
  };
  const nlohmann::json* game = row_of("game");
  const nlohmann::json* rmhc = row_of("rmhc");
  const double hand = agents[1].fitness;
  const double master_count = MasterSearch::count(data.fitness.space());
  // H1 and H2: MASTER cannot run (its count is the comparison H2 can make).
  const bool h1 = game && (*game)["best_fitness"].get<double>() >= hand;
  bool h2 = true;
  std::vector<std::string> h2_evidence;
  for (const auto* r : {game, rmhc}) {
    if (!r) continue;
    h2 &= (*r)["mean_fes_to_best"].get<double>() < master_count;
    h2_evidence.push_back(fmt::format("{} {:.1f}", (*r)["algorithm"].get<std::string>(), (*r)["mean_fes_to_best"].get<double>()));
  }
  // H3: every mapping agent sooner than no transfer (the paper's agents, one best mapping
  // each; the trials' agents are judged apart); the random-weights control is tested too.
  bool h3 = true;
  std::map<std::string, bool> faster;
  for (std::size_t a = 1; a < agents.size(); ++a) {
    faster[agents[a].name] = tests.test("H3", agents[a].name, "no-transfer", "faster than no transfer")["a_faster_significantly"].get<bool>();
    if (agents[a].mapping) h3 &= faster[agents[a].name];
  }
  for (std::size_t a = 1; a + 1 < agents.size(); ++a)
    tests.test("vs random weights", agents[a].name, "random-weights", "beside the paper: the mapping, not the weights' scale, helps");
  // H4: GAME-RMHC's agent at least as long as GAME's; the MASTER half cannot be tested here.
  std::vector<std::string> h4_evidence{"GAME's agent takes at most as long as MASTER's: not testable (MASTER cannot run in Keepaway)"};
  bool h4 = true;
  if (game && rmhc) {
    const std::string game_agent = agent_of(agents, "game").name, rmhc_agent = agent_of(agents, "rmhc").name;
    if (game_agent != rmhc_agent)
      h4 = tests.claim("H4", rmhc_agent, game_agent, "GAME-RMHC's agent takes at least as long as GAME's", "a_faster_significantly", "hours",
                       h4_evidence);
    else
      h4_evidence.push_back("GAME-RMHC's agent takes at least as long as GAME's: the same mapping, one agent");
  }
  nlohmann::json rows = {
      {{"id", "H1"},
       {"claim", "GAME finds a mapping at least as fit (offline) as the hand-coded mapping (MASTER cannot run in Keepaway)"},
       {"supported", h1},
       {"evidence", fmt::format("best fitness: GAME {:.6f}, hand-coded {:.6f}", game ? (*game)["best_fitness"].get<double>() : 0.0, hand)}},
      {{"id", "H2"},
       {"claim", "GAME and GAME-RMHC find their best mapping with fewer FEs than MASTER would need"},
       {"supported", h2},
       {"evidence", fmt::format("mean FEs to best: {}; MASTER: {:.3g} single action evaluations", fmt::join(h2_evidence, ", "), master_count)}},
      {{"id", "H3"},
       {"claim", "every transfer agent reaches the threshold sooner than no transfer (rank-sum p < 0.05)"},
       {"supported", h3},
       {"evidence", "see the H3 rows of the tests (the random-weights control is tested but is not a transfer agent)"}},
      {{"id", "H4"},
       {"claim",
        "GAME's agent takes at most as long as MASTER's, and GAME-RMHC's at least as long as GAME's "
        "(no significant difference the other way, rank-sum p < 0.05)"},
       {"supported", h4},
       {"evidence", fmt::format("{}", fmt::join(h4_evidence, "; "))}}};
  // H5: does the offline fitness order the mappings as their transfer benefit does?
  rows.push_back(h5_row(agents, times, keepaway_methods::kCmacWeights, "mappings"));
  add_trial_agent_hypotheses(rows, tests, agents, faster);
  return {rows, tests.rows()};
}

}  // namespace

nlohmann::json KeepawayDomain::summarize(const ExperimentData& data, const std::vector<TransferAgent>& agents, const TrialFiles& trials) const {
  const bool paper_pair = is_paper_pair(config_.source_env, config_.target_env);
  const nlohmann::json table = table2(data, paper_pair);
  const Hypotheses h = hypotheses(data, table, agents, hours_to_threshold(agents, trials));
  return {{"experiment", name()},
          {"config", config_.to_json()},
          {"transition", config_.transition},
          {"source_tuples", data.source.size()},
          {"target_tuples", data.target.size()},
          {"hand_coded_fitness", agents[1].fitness},
          {"paper_hand_coded_fitness", paper_pair ? nlohmann::json(kPaperHandCodedFitness) : nlohmann::json(nullptr)},
          {"hand_coded_mapping", describe(*agents[1].mapping, data.source.task, data.models.bank.task())},
          {"master_count", MasterSearch::count(data.fitness.space())},
          {"table2", table},
          {"transfer", transfer_rows(data, agents, trials)},
          {"tests", h.tests},
          {"hypotheses", h.rows},
          {"source_hours_offset", config_.source_hours}};
}

}  // namespace game
