// A tiny transfer experiment on the third task family (tests/relay_family.cpp), relay-2 ->
// relay-3, through the generic pipeline with a domain written here from the library's parts
// alone: the source runners learn while recorded (data/collect.h), D_target is a random
// exploration, the networks are fitted, GAME-RMHC searches, and the target runners learn
// from no transfer, from CMAC weights through the hand-coded and the searched mappings, and
// from the random-weights control. Every stage's files land, and a resumed run redoes nothing
// and gives the same summary.

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>

#include "data/collect.h"
#include "data/dataset_file.h"
#include "envs/registry.h"
#include "experiments/runner/pipeline.h"
#include "experiments/runner/search_summary.h"
#include "rl/agent_file.h"
#include "rl/learning_defaults.h"
#include "rl/sarsa_deciders.h"
#include "small_mountain_car_problem.h"
#include "test_support.h"
#include "transfer/decider_learning.h"
#include "util/random.h"
#include "util/seed_streams.h"

namespace game {
namespace {

namespace fs = std::filesystem;

class RelayDomain final : public TransferDomain {
 public:
  std::string name() const override { return "relay"; }
  nlohmann::json config_json() const override { return {{"source", "relay-2"}, {"target", "relay-3"}, {"trials", kTrials}}; }
  std::uint64_t seed() const override { return 3; }
  std::string source_agent_file() const override { return "source.agent"; }
  std::string source_task_name() const override { return "relay-2"; }
  std::string target_task_name() const override { return "relay-3"; }
  std::vector<std::string> trial_only_keys() const override { return {"trials"}; }

  void make_source(const fs::path& dataset, const fs::path& agent, const ExperimentProgress&) override {
    const auto process = make_decision_process("relay-2");
    const LearningDefaults d = learning_defaults(process->spec());
    SarsaDeciders runners(*process, d.tile_coding, d.sarsa, false, derive_seed(seed(), seed_streams::kAgent));
    const CollectionPlan plan{0, 0.3, seed(), TransitionKind::Decision, "train"};
    save_dataset(dataset.string(), collect(*process, runners, plan));
    save_agents(agent.string(), runners.weight_sets(), {process->spec(), seed(), 0});
  }
  std::optional<TargetExploration> target_exploration() const override {
    const CollectionPlan plan{60, 0.0, derive_seed(seed(), seed_streams::kTargetExploration), TransitionKind::Decision, "random"};
    return TargetExploration{[] { return make_decision_process("relay-3"); }, plan, "target: exploring relay-3"};
  }
  TrainerOptions models_options() const override {
    return {testing::SmallMountainCarProblem::tiny_grid(), 0, 0.2, derive_seed(seed(), seed_streams::kModels), true};
  }
  std::vector<SearchPlan> searches() const override { return {{"rmhc", "rmhc", "fitness", nlohmann::json::object(), 2, 30}}; }

  std::vector<TransferAgent> prepare_agents(const ExperimentData& data, const ExperimentOptions&, const ExperimentProgress&) override {
    source_ = std::make_shared<const LoadedAgent>(load_agent((data.out / source_agent_file()).string()));
    const IntertaskMapping hand = hand_coded_mapping(data.source.task, data.models.bank.task());
    const nlohmann::json cmac = nlohmann::json::object();  // the methods' defaults
    agents_ = {{"no-transfer", "none", std::nullopt, {}, 0, {}}, {"hand-coded", "cmac weights", hand, {}, data.fitness.fitness(hand), {}}};
    agents_.back().method_settings = cmac;
    add_search_agents(agents_, 2, data, {"rmhc"}, "cmac weights", {}, cmac);
    agents_.push_back({"random-weights", "random weights", std::nullopt, {}, 0, {}});
    return agents_;
  }
  int transfer_trials() const override { return kTrials; }
  nlohmann::json run_trial(std::size_t a, int trial, std::uint64_t trial_seed) const override {
    ++trials_run_;
    const auto process = make_decision_process("relay-3");
    const LearningDefaults d = learning_defaults(process->spec());
    SarsaDeciders runners(*process, d.tile_coding, d.sarsa, false, derive_seed(trial_seed, seed_streams::kAgent));
    agents_[a].start_for(trial, source_, process->spec())->apply(runners.mutable_weight_sets(), trial_seed);
    DeciderLearningSpec spec;
    spec.hours = 0.1;
    const DeciderLearningResult r = learn_deciders(*process, runners, spec, trial_seed);
    return {{"episodes", r.seconds.size()}, {"mean_seconds", r.mean_seconds(0, r.seconds.size())}};
  }
  std::string trial_problem(const nlohmann::json& trial) const override {
    return trial.contains("mean_seconds") && trial["mean_seconds"].is_number() && trial.contains("episodes") ? "" : "no mean_seconds";
  }
  nlohmann::json summarize(const ExperimentData& data, const std::vector<TransferAgent>& agents, const TrialFiles& trials) const override {
    nlohmann::json rows = nlohmann::json::array();
    for (std::size_t a = 0; a < agents.size(); ++a) {
      double sum = 0;
      for (const auto& t : trials[a]) sum += t["mean_seconds"].get<double>();
      nlohmann::json row = agents[a].identity();
      row["mean_seconds"] = sum / static_cast<double>(trials[a].size());
      rows.push_back(row);
    }
    return {{"table", search_table(data)}, {"agents", rows}};
  }

  mutable std::atomic<int> trials_run_{0};

 private:
  static constexpr int kTrials = 2;
  std::vector<TransferAgent> agents_;
  std::shared_ptr<const LoadedAgent> source_;
};

TEST(ThirdFamilyExperiment, RunsEveryStageAndResumesWithoutRedoingAny) {
  game::testing::ScratchDir dir;
  ExperimentOptions options;
  options.out = dir.file("relay");
  options.threads = 2;
  RelayDomain domain;
  const nlohmann::json summary = run_experiment(domain, options);
  for (const char* file : {"d_source.pt", "d_target.pt", "source.agent", "models.pt", "search/rmhc.json", "summary.json",
                           "transfer/no-transfer/trial-000.json", "transfer/hand-coded/trial-001.json", "transfer/random-weights/trial-001.json"})
    EXPECT_TRUE(fs::exists(fs::path(options.out) / file)) << file;
  EXPECT_EQ(load_dataset((fs::path(options.out) / "d_target.pt").string()).task.name, "relay-3");
  const auto& agents = summary.at("agents");
  ASSERT_GE(agents.size(), 3u);
  for (const auto& row : agents) EXPECT_GT(row.at("mean_seconds").get<double>(), 0.0) << row.dump();
  EXPECT_EQ(domain.trials_run_, static_cast<int>(agents.size()) * 2);

  RelayDomain again;
  options.resume = true;
  EXPECT_EQ(run_experiment(again, options), summary);
  EXPECT_EQ(again.trials_run_, 0) << "a resumed run runs no trial again";
}

}  // namespace
}  // namespace game
