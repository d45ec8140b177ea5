// The experiment pipeline on a toy domain: a linear two-variable task as both source and
// target, and a toy transfer whose "time to threshold" is a known function of the mapping's
// fitness and the trial seed. Every stage runs, the files land where the pipeline promises,
// agents share trial seeds, and a resumed run redoes nothing and gives the same summary.

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>

#include <fmt/format.h>

#include "data/dataset_file.h"
#include "experiments/runner/pipeline.h"
#include "experiments/runner/search_summary.h"
#include "experiments/runner/transfer_tests.h"
#include "fitness/mapped_fitness.h"
#include "models/bank_file.h"
#include "search/searcher_factory.h"
#include "test_support.h"
#include "util/atomic_file.h"
#include "util/errors.h"

namespace game {
namespace {

namespace fs = std::filesystem;

// A searcher from outside the library, through the registry: it evaluates the mapping of
// every target variable to source variable 0 and every target action to source action 0.
class FirstGenesSearch final : public Searcher {
 public:
  std::string name() const override { return "first-genes"; }
  nlohmann::json settings_json() const override { return nlohmann::json::object(); }
  SearchResult run(MappingFitness& fitness, long, std::uint64_t) const override {
    SearchLog log(name(), fitness);
    const MappingSpace space = fitness.space();
    log.evaluate(
        {std::vector<int>(static_cast<std::size_t>(space.target_variables), 0), std::vector<int>(static_cast<std::size_t>(space.target_actions), 0)});
    return log.finish();
  }
};

const bool kRegistered = [] {
  register_searcher("first-genes", [](const nlohmann::json&) { return std::make_unique<FirstGenesSearch>(); });
  return true;
}();

class ToyDomain : public TransferDomain {
 public:
  explicit ToyDomain(int trials = 3) : trials_(trials) {}

  std::string name() const override { return "toy"; }
  nlohmann::json config_json() const override { return {{"trials", trials_}}; }
  std::uint64_t seed() const override { return 5; }
  std::string source_agent_file() const override { return "toy.agent"; }
  std::string source_task_name() const override { return "toy"; }
  std::string target_task_name() const override { return "toy"; }
  std::vector<std::string> trial_only_keys() const override { return {"trials"}; }
  std::string trial_problem(const nlohmann::json& trial) const override { return trial.contains("time") && trial["time"].is_number() ? "" : "no time"; }
  void make_source(const fs::path& dataset, const fs::path& agent, const ExperimentProgress&) override {
    ++made_;
    save_dataset(dataset.string(), testing::linear_dataset(300, 1));
    write_file_atomically(agent.string(), std::string("toy agent\n"));
  }
  TransitionDataset make_target(const ExperimentProgress&) override {
    ++made_;
    return testing::linear_dataset(400, 2);
  }
  TrainerOptions models_options() const override {
    GridSpec grid;
    grid.hidden_layers = {{4}};
    grid.activations = {Activation::Tanh};
    grid.learning_rates = {0.01};
    grid.epochs = {3};
    grid.refit_restarts = 1;
    return {grid, 0, 0.2, 3, true};
  }
  std::vector<SearchPlan> searches() const override {
    return {{"game", "game", "fitness", {{"population", 4}, {"tournament", 2}, {"elite", 1}}, 2, 20},
            {"rmhc", "rmhc", "fitness", nlohmann::json::object(), 2, 20},
            {"master", "master", "fitness", nlohmann::json::object(), 1, 0},
            {"first-genes", "first-genes", "fitness", nlohmann::json::object(), 1, 1},
            {"rmhc@discriminative", "rmhc", "discriminative", nlohmann::json::object(), 2, 20}};
  }
  std::vector<TransferAgent> prepare_agents(const ExperimentData& data, const ExperimentOptions&, const ExperimentProgress&) override {
    const IntertaskMapping identity{{0, 1}, {0, 1}};
    agents_ = {{"none", "none", std::nullopt, {}, 0, {}}, {"identity", "toy", identity, {}, data.fitness.fitness(identity), {}}};
    add_search_agents(agents_, 2, data, {"game", "rmhc", "master", "first-genes", "rmhc@discriminative"}, "toy", {});
    return agents_;
  }
  int transfer_trials() const override { return trials_; }
  // Time: 100 x (1 - fitness) for a mapping, 100 without, plus the seed's share.
  nlohmann::json run_trial(std::size_t agent, int, std::uint64_t seed) const override {
    ++trials_run_;
    const TransferAgent& a = agents_[agent];
    return {{"time", 100.0 * (a.mapping ? 1.0 - a.fitness : 1.0) + static_cast<double>(seed % 7)}};
  }
  nlohmann::json summarize(const ExperimentData& data, const std::vector<TransferAgent>& agents, const TrialFiles& trials) const override {
    TimesByAgent times;
    for (std::size_t a = 0; a < agents.size(); ++a)
      for (const auto& t : trials[a]) times[agents[a].name].push_back(t["time"].get<double>());
    TransferTests tests(times);
    for (std::size_t a = 1; a < agents.size(); ++a) tests.test("faster", agents[a].name, "none");
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& agent : agents) rows.push_back(agent.identity());
    return {{"table", search_table(data)}, {"agents", rows}, {"tests", tests.rows()}};
  }

  int made_ = 0;
  mutable std::atomic<int> trials_run_{0};

 private:
  int trials_;
  std::vector<TransferAgent> agents_;
};

// A searcher on the transferred values, in a domain with no transfer method to judge.
class ToyDomainOnTransferredValues : public ToyDomain {
 public:
  std::vector<SearchPlan> searches() const override {
    auto plans = ToyDomain::searches();
    plans.push_back({"rmhc@transferred-value", "rmhc", "transferred-value", nlohmann::json::object(), 1, 5});
    return plans;
  }
};

TEST(Pipeline, AnObjectiveTheDomainCannotScoreIsRefusedBeforeAnyWork) {
  testing::ScratchDir dir;
  ExperimentOptions options;
  options.out = dir.file("toy");
  ToyDomainOnTransferredValues toy;
  try {
    run_experiment(toy, options);
    ADD_FAILURE() << "expected a refusal";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no transfer method"), std::string::npos) << e.what();
  }
  EXPECT_EQ(toy.made_, 0);
  EXPECT_FALSE(fs::exists(options.out));
}

TEST(Pipeline, RunsEveryStageOfAToyDomainAndResumesWithoutRedoingAny) {
  testing::ScratchDir dir;
  ExperimentOptions options;
  options.out = dir.file("toy");
  options.threads = 2;
  ToyDomain toy;
  const nlohmann::json summary = run_experiment(toy, options);
  for (const char* file : {"experiment.json", "d_source.pt", "toy.agent", "d_target.pt", "models.pt", "models.report.json", "search/game.json",
                           "search/rmhc.json", "search/master.json", "summary.json"})
    EXPECT_TRUE(fs::exists(fs::path(options.out) / file)) << file;
  EXPECT_EQ(toy.made_, 2);
  const int agents = static_cast<int>(summary["agents"].size());
  EXPECT_GE(agents, 4);  // none, identity, and at least the searchers' two distinct mappings
  EXPECT_EQ(toy.trials_run_, agents * 3);
  // Table rows in plan order, each counting its trials.
  ASSERT_TRUE(kRegistered);
  ASSERT_EQ(summary["table"].size(), 5u);
  EXPECT_EQ(summary["table"][0]["algorithm"], "game");
  EXPECT_EQ(summary["table"][0]["trials"], 2);
  EXPECT_EQ(summary["table"][2]["trials"], 1);
  // The registered searcher ran as a stage of its own, its one mapping an agent.
  EXPECT_EQ(summary["table"][3]["algorithm"], "first-genes");
  const auto first = nlohmann::json::parse(read_file((fs::path(options.out) / "search" / "first-genes.json").string()));
  EXPECT_EQ(first["trials"][0]["fes"], 1);
  EXPECT_EQ(first["trials"][0]["state"], (std::vector<int>{0, 0}));
  // The plan on another objective: its best by that score, reported by the paper's fitness.
  const auto& on_discriminative = summary["table"][4];
  EXPECT_EQ(on_discriminative["algorithm"], "rmhc@discriminative");
  EXPECT_EQ(on_discriminative["objective"], "discriminative");
  const auto discriminative = nlohmann::json::parse(read_file((fs::path(options.out) / "search" / "rmhc@discriminative.json").string()));
  EXPECT_EQ(discriminative["objective"], "discriminative");
  const TransitionDataset source = load_dataset((fs::path(options.out) / "d_source.pt").string());
  const LoadedBank bank = load_bank((fs::path(options.out) / "models.pt").string());
  MappedFitness paper(bank.bank, source);
  const auto& best = best_trial(discriminative);
  EXPECT_EQ(on_discriminative["best_score"], best["fitness"]);
  EXPECT_DOUBLE_EQ(on_discriminative["best_fitness"].get<double>(), paper.fitness(mapping_of(best)));
  for (const auto& t : discriminative["trials"]) EXPECT_DOUBLE_EQ(t["paper_fitness"].get<double>(), paper.fitness(mapping_of(t)));
  EXPECT_NE(on_discriminative["best_score"], on_discriminative["best_fitness"]);
  bool has_first_agent = false;
  for (const auto& agent : summary["agents"]) has_first_agent |= agent["mapping"] == "0,0|0,0";
  EXPECT_TRUE(has_first_agent);
  // Trial files carry the agent's identity and the common seeds 5, 6, 7.
  for (const auto& agent : summary["agents"])
    for (int t = 0; t < 3; ++t) {
      const auto file = fs::path(options.out) / "transfer" / agent["agent"].get<std::string>() / fmt::format("trial-{:03d}.json", t);
      const auto j = nlohmann::json::parse(read_file(file.string()));
      EXPECT_EQ(j["seed"], 5 + t);
      EXPECT_EQ(j["agent"], agent["agent"]);
      EXPECT_EQ(j["mapping"], agent["mapping"]);
    }

  // Resumed: no stage and no trial runs again, and the summary is the same.
  options.resume = true;
  ToyDomain again;
  EXPECT_EQ(run_experiment(again, options), summary);
  EXPECT_EQ(again.made_, 0);
  EXPECT_EQ(again.trials_run_, 0);
  // A removed trial file is the only thing redone.
  fs::remove(fs::path(options.out) / "transfer" / "identity" / "trial-001.json");
  ToyDomain third;
  EXPECT_EQ(run_experiment(third, options), summary);
  EXPECT_EQ(third.trials_run_, 1);

  // Another config is refused without --force; with it the folder starts over.
  ToyDomain other(2);
  EXPECT_THROW(run_experiment(other, options), InputError);
  options.force = true;
  run_experiment(other, options);
  EXPECT_EQ(other.made_, 2);
}

}  // namespace
}  // namespace game
