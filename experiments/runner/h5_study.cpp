#include "experiments/runner/h5_study.h"

#include <algorithm>
#include <limits>
#include <sstream>

#include <fmt/format.h>

#include "data/dataset_file.h"
#include "experiments/runner/h5_candidates.h"
#include "experiments/runner/search_file.h"
#include "experiments/runner/search_objectives.h"
#include "experiments/runner/search_summary.h"
#include "experiments/runner/transfer_tests.h"
#include "fitness/search_trials.h"
#include "objectives/objective_factory.h"
#include "search/searcher_factory.h"
#include "stats/bootstrap.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/memory_budget.h"
#include "util/parallel_jobs.h"
#include "util/random.h"
#include "util/seed_streams.h"

namespace game {

namespace fs = std::filesystem;

namespace {

constexpr double kGoalRho = 0.6;  // the goal: rho >= 0.6 against minus the time to threshold

// Copies `name` from the run folder `from` into `out` unless it is there (temporary name, then rename).
void import_file(const fs::path& from, const fs::path& out, const std::string& name) {
  const fs::path to = out / name, source = from / name;
  if (fs::exists(to)) return;
  if (!fs::exists(source)) throw IoError(fmt::format("{}: missing (--from needs a finished run folder of the domain's experiment)", source.string()));
  create_folder(to.parent_path().string());
  // Read as any input (a regular file, refused otherwise) and written atomically: a FIFO or a
  // link to /dev/zero planted in the folder is one error, not a half-imported study.
  write_file_atomically(to.string(), read_file(source.string()), /*binary=*/true);
}

double number_or(const nlohmann::json& j, const char* key, double fallback) { return j.contains(key) ? j[key].get<double>() : fallback; }

}  // namespace

H5Study::H5Study(std::unique_ptr<TransferDomain> domain, DomainBenefit benefit, H5Config config, std::string from)
    : domain_(std::move(domain)), benefit_(std::move(benefit)), config_(std::move(config)), from_(std::move(from)) {
  const nlohmann::json d = domain_->config_json();
  benefits_ = {config_.jump_episodes, config_.auc_episodes, number_or(d, "max_hours", 30), number_or(d, "curve_step_hours", 0.25)};
  // Its own searches' records, besides what the pipeline checks of the domain's.
  const auto searches = static_cast<long double>(config_.search_objectives.size());
  refuse_beyond_memory(searches * search_record_bytes(config_.search_trials, static_cast<long double>(config_.search_fes)), "experiment h5",
                       fmt::format("{} objectives' searches of {} trials x {} FEs", config_.search_objectives.size(), config_.search_trials, config_.search_fes),
                       "lower search.fes or search.trials");
}

nlohmann::json H5Study::config_json() const {
  return {{"domain", domain_->config_json()}, {"h5", config_.to_json()}, {"from", from_.empty() ? nlohmann::json(nullptr) : nlohmann::json(from_)}};
}

void H5Study::make_source(const fs::path& dataset, const fs::path& agent, const ExperimentProgress& progress) {
  if (from_.empty()) return domain_->make_source(dataset, agent, progress);
  // Every stage's file before D_source and the source agent, which the pipeline checks: a run
  // killed while importing imports the rest when it resumes.
  progress("source, target, models, searches: copied from " + from_, 0, 1);
  const fs::path out = dataset.parent_path();
  import_file(from_, out, "d_target.pt");
  if (fs::exists(fs::path(from_) / "models.report.json")) import_file(from_, out, "models.report.json");
  import_file(from_, out, "models.pt");
  for (const SearchPlan& plan : searches()) import_file(from_, out, "search/" + plan.name + ".json");
  import_file(from_, out, agent.filename().string());
  import_file(from_, out, dataset.filename().string());
}

// The domain's own exploration, or none where the study reuses a finished run's D_target.
std::optional<TargetExploration> H5Study::target_exploration() const {
  return from_.empty() ? domain_->target_exploration() : std::nullopt;
}

TransitionDataset H5Study::make_target(const ExperimentProgress& progress) {
  if (from_.empty()) return domain_->make_target(progress);
  return load_dataset((fs::path(from_) / "d_target.pt").string());
}

std::vector<TransferAgent> H5Study::prepare_agents(const ExperimentData& data, const ExperimentOptions& options, const ExperimentProgress& progress) {
  const TaskSpec& source_task = data.source.task;
  const TaskSpec& target_task = data.models.bank.task();
  const IntertaskMapping hand = hand_coded_mapping(source_task, target_task);
  const StudyObjectives objectives = study_objectives(data, *domain_, config_, options.threads);
  std::vector<std::pair<std::string, IntertaskMapping>> searched;
  for (const std::string& objective : config_.search_objectives) {
    const std::string stage = "search: objective " + objective;
    progress(stage, 0, config_.search_trials);
    const fs::path file = data.out / "search" / ("objective-" + objective + ".json");
    const nlohmann::json search = stage_json(file, [&] {
      nlohmann::json settings = nlohmann::json::object();
      for (const SearchPlan& plan : data.plans)
        if (plan.name == config_.search_searcher) settings = plan.settings;  // its run on the paper's fitness
      const auto searcher = make_searcher(config_.search_searcher, settings);
      int done = 0;
      nlohmann::json j = run_search_trials(
          *searcher, [&] { return make_objective(objective, objectives.inputs, objectives.settings); }, source_task, target_task,
          config_.search_trials, config_.search_fes, derive_seed(seed(), seed_streams::kH5Search),
          [&](int, const nlohmann::json&) { progress(stage, ++done, config_.search_trials); });
      j["objective"] = objective;
      return j;
    });
    check_search_file(search, {config_.search_trials, true, nullptr}, source_task, target_task, file.string());
    searched.emplace_back(objective, mapping_of(best_trial(search)));
  }
  progress("candidates", 0, 1);
  const fs::path candidates_file = data.out / "candidates.json";
  const nlohmann::json listed = stage_json(candidates_file, [&] {
    nlohmann::json list = nlohmann::json::array();
    for (const TransferAgent& c : h5_candidates(data, hand, searched, config_, derive_seed(seed(), seed_streams::kH5Candidates)))
      list.push_back({{"name", c.name},
                      {"mapping", c.mapping->id()},
                      {"state", c.mapping->state},
                      {"action", c.mapping->action},
                      {"description", describe(*c.mapping, source_task, target_task)},
                      {"found_by", c.found_by},
                      {"fitness", c.fitness}});
    return list;
  });
  if (!listed.is_array()) throw IoError(fmt::format("{}: must be a list of candidates (remove it to list them again)", candidates_file.string()));
  std::vector<TransferAgent> candidates;
  for (const auto& c : listed) {
    const std::string where = fmt::format("candidate {}", candidates.size());
    check_mapping_record(c, source_task, target_task, candidates_file.string(), where);
    if (!c.contains("name") || !c["name"].is_string() || !c.contains("found_by") || !c["found_by"].is_array() ||
        !std::all_of(c["found_by"].begin(), c["found_by"].end(), [](const nlohmann::json& f) { return f.is_string(); }))
      throw IoError(fmt::format("{}: {} needs a 'name' and a 'found_by' list of names (remove it to list them again)", candidates_file.string(), where));
    candidates.push_back(
        {c["name"], "", mapping_of(c), c["found_by"].get<std::vector<std::string>>(), c["fitness"].get<double>(), nlohmann::json::object()});
  }
  std::vector<TransferAgent> agents = domain_->prepare_mapping_agents(data, std::move(candidates));
  scores_ = stage_json(data.out / "scores.json", [&] { return score_candidates(objectives, agents, progress); });
  return agents;
}

StudyObjectives study_objectives(const ExperimentData& data, const TransferDomain& domain, const H5Config& config, int threads) {
  auto transfer = domain_transferred_values(domain, data.out, data.models.bank.task());
  ObjectiveSettings settings;
  settings.value_tuples = static_cast<std::size_t>(config.value_tuples);
  settings.rollout_starts = static_cast<std::size_t>(config.rollout_starts);
  settings.rollout_horizon = config.rollout_horizon;
  settings.seed = derive_seed(domain.seed(), seed_streams::kH5Scores);
  settings.threads = threads;
  return {transfer, {data.models.bank, data.source, &data.target, transfer}, settings};
}

nlohmann::json score_candidates(const StudyObjectives& objectives, const std::vector<TransferAgent>& agents, const ExperimentProgress& progress) {
  std::vector<IntertaskMapping> mappings;
  for (const auto& a : agents) mappings.push_back(*a.mapping);
  nlohmann::json scores = nlohmann::json::object();
  long done = 0;
  for (const std::string& name : objective_names()) {
    progress("scores: " + name, done++, static_cast<long>(objective_names().size()));
    const auto objective = make_objective(name, objectives.inputs, objectives.settings);
    const std::vector<double> values = objective->fitness_batch(mappings);
    for (std::size_t i = 0; i < agents.size(); ++i) scores[agents[i].name][name] = values[i];
  }
  return {{"objectives", objective_names()}, {"scores", scores}};
}

// Online re-ranking, simulated on the study's own trials: the top k of each objective are
// looked at through trial 0's first episodes, the best looking is kept, and its mean time over
// the other trials plus the looks' cost is set beside the objective's top-1 on those trials.
nlohmann::json H5Study::rerank_rows(const std::vector<TransferAgent>& agents, const TrialFiles& trials,
                                    const std::vector<std::string>& objectives) const {
  nlohmann::json rows = nlohmann::json::array();
  if (config_.rerank_k < 1 || config_.trials < 2) return rows;
  auto later_time = [&](std::size_t a) {
    double sum = 0;
    for (std::size_t t = 1; t < trials[a].size(); ++t) sum += benefit_.of_trial(benefits_, trials[a][t]).time;
    return sum / static_cast<double>(trials[a].size() - 1);
  };
  for (const auto& o : objectives) {
    std::vector<std::size_t> order(agents.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
      return scores_["scores"][agents[x].name][o].get<double>() > scores_["scores"][agents[y].name][o].get<double>();
    });
    const std::size_t k = std::min(order.size(), static_cast<std::size_t>(config_.rerank_k));
    std::size_t chosen = order[0];
    double best_look = -std::numeric_limits<double>::infinity(), cost = 0;
    nlohmann::json looked = nlohmann::json::array();
    for (std::size_t i = 0; i < k; ++i) {
      const EarlyLook look = benefit_.early_look(trials[order[i]][0], config_.rerank_episodes);
      cost += look.cost;
      looked.push_back({{"candidate", agents[order[i]].name}, {"performance", look.performance}, {"cost", look.cost}});
      if (look.performance > best_look) best_look = look.performance, chosen = order[i];
    }
    const double offline = later_time(order[0]), reranked = later_time(chosen);
    rows.push_back({{"objective", o},
                    {"k", k},
                    {"episodes", config_.rerank_episodes},
                    {"offline_best", agents[order[0]].name},
                    {"offline_time", offline},
                    {"reranked", agents[chosen].name},
                    {"reranked_time", reranked},
                    {"cost", cost},
                    {"reranked_time_with_cost", reranked + cost},
                    {"looked", looked},
                    {"beats_offline", reranked + cost < offline}});
  }
  return rows;
}

namespace {

// The candidate whose mapping `origin` found ("" when none did).
std::string agent_found_by(const std::vector<TransferAgent>& agents, const std::string& origin) {
  for (const TransferAgent& agent : agents)
    if (std::find(agent.found_by.begin(), agent.found_by.end(), origin) != agent.found_by.end()) return agent.name;
  return "";
}

}  // namespace

struct H5Study::CandidateTable {
  nlohmann::json rows = nlohmann::json::array();
  std::map<std::string, std::vector<double>> scores, benefits;  // by objective; by benefit, oriented
};

H5Study::CandidateTable H5Study::candidate_table(const ExperimentData& data, const std::vector<TransferAgent>& agents, const TrialFiles& trials,
                                                 const std::vector<std::string>& objectives) const {
  CandidateTable table;
  std::ostringstream csv;
  csv << "candidate,found_by,mapping";
  for (const auto& o : objectives) csv << "," << o;
  for (const auto& b : benefit_names()) csv << "," << b;
  csv << ",reached,trials\n";
  for (std::size_t a = 0; a < agents.size(); ++a) {
    const TransferAgent& agent = agents[a];
    const nlohmann::json measured = benefit_measures(benefit_, benefits_, trials[a]);
    const nlohmann::json& scores = scores_["scores"].at(agent.name);
    std::vector<double> times;
    for (const auto& t : trials[a]) times.push_back(benefit_.of_trial(benefits_, t).time);
    table.rows.push_back({{"name", agent.name},
                          {"mapping", agent.mapping->id()},
                          {"description", describe(*agent.mapping, data.source.task, data.models.bank.task())},
                          {"found_by", agent.found_by},
                          {"scores", scores},
                          {"benefits", measured},
                          {"times", times}});
    std::string by;
    for (const auto& f : agent.found_by) by += (by.empty() ? "" : "+") + f;
    csv << "\"" << agent.name << "\",\"" << by << "\",\"" << agent.mapping->id() << "\"";
    for (const auto& o : objectives) {
      csv << "," << fmt::format("{:.10g}", scores.at(o).get<double>());
      table.scores[o].push_back(scores.at(o).get<double>());
    }
    for (const auto& b : benefit_names()) {
      csv << "," << fmt::format("{:.10g}", measured[b].get<double>());
      table.benefits[b].push_back(measured["oriented"][b].get<double>());
    }
    csv << "," << measured["reached"].get<int>() << "," << trials[a].size() << "\n";
  }
  write_file_atomically((data.out / "h5.csv").string(), csv.str());
  return table;
}

nlohmann::json H5Study::correlation_rows(const CandidateTable& table, const std::vector<std::string>& objectives) const {
  nlohmann::json correlations = nlohmann::json::array();
  std::uint64_t index = 0;
  for (const auto& o : objectives)
    for (const auto& b : benefit_names()) {
      const CorrelationInterval c =
          spearman_bootstrap(table.scores.at(o), table.benefits.at(b), config_.bootstrap, derive_seed(seed(), seed_streams::kH5Bootstrap, index++));
      correlations.push_back({{"objective", o},
                              {"benefit", b},
                              {"rho", c.rho},
                              {"low", c.low},
                              {"high", c.high},
                              {"n", table.scores.at(o).size()},
                              {"resamples", c.resamples},
                              {"goal_met", b == "time_to_threshold" && c.rho >= kGoalRho && c.low > 0}});
    }
  return correlations;
}

nlohmann::json H5Study::searched_rows(const std::vector<TransferAgent>& agents, const std::string& best, const std::string& paper,
                                      TransferTests& tests) const {
  nlohmann::json searched = nlohmann::json::array();
  for (const std::string& objective : config_.search_objectives) {
    const std::string agent = agent_found_by(agents, "search:" + objective);
    if (agent.empty()) continue;
    nlohmann::json entry = {{"objective", objective}, {"candidate", agent}, {"best_predicting", objective == best}};
    if (agent != "hand-coded") entry["vs_hand_coded"] = tests.test("searched " + objective, agent, "hand-coded");
    if (!paper.empty() && agent != paper) entry["vs_paper_fitness_best"] = tests.test("searched " + objective, agent, paper);
    searched.push_back(entry);
  }
  return searched;
}

nlohmann::json H5Study::summarize(const ExperimentData& data, const std::vector<TransferAgent>& agents, const TrialFiles& trials) const {
  const auto objectives = scores_["objectives"].get<std::vector<std::string>>();
  const CandidateTable table = candidate_table(data, agents, trials, objectives);
  const nlohmann::json correlations = correlation_rows(table, objectives);
  std::string best;
  double best_rho = -2;
  for (const auto& c : correlations)
    if (c["benefit"] == "time_to_threshold" && c["rho"].get<double>() > best_rho) best_rho = c["rho"], best = c["objective"];
  // The searched objectives' mappings against the hand-coded one and the paper fitness's.
  TimesByAgent times;
  for (const auto& row : table.rows) times[row["name"].get<std::string>()] = row["times"].get<std::vector<double>>();
  TransferTests tests(times);
  const std::string paper =
      agent_found_by(agents, "search:fitness").empty() ? agent_found_by(agents, "game") : agent_found_by(agents, "search:fitness");
  const nlohmann::json searched = searched_rows(agents, best, paper, tests);
  const nlohmann::json rerank = rerank_rows(agents, trials, objectives);
  nlohmann::json hypotheses = nlohmann::json::array();
  for (const auto& c : correlations)
    if (c["benefit"] == "time_to_threshold")
      hypotheses.push_back({{"id", "H5 (" + c["objective"].get<std::string>() + ")"},
                            {"claim", "a higher score gives a shorter time to threshold: rho(score, -time) >= 0.6, its 95% interval above 0"},
                            {"supported", c["goal_met"]},
                            {"evidence", fmt::format("rho {:.3f} [{:.3f}, {:.3f}] over {} candidates", c["rho"].get<double>(), c["low"].get<double>(),
                                                     c["high"].get<double>(), c["n"].get<std::size_t>())}});
  return {{"experiment", name()},
          {"domain", domain_->name()},
          {"objectives", objectives},
          {"benefits", benefit_names()},
          {"benefit_sign", table.rows.empty() ? nlohmann::json(nullptr) : table.rows[0]["benefits"]["sign"]},
          {"trials", config_.trials},
          {"candidates", table.rows},
          {"correlations", correlations},
          {"best_objective", best},
          {"best_objective_rho", best_rho},
          {"paper_fitness_best", paper},
          {"searched", searched},
          {"tests", tests.rows()},
          {"rerank", rerank},
          {"hypotheses", hypotheses}};
}

}  // namespace game
