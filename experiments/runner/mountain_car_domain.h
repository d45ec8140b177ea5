#pragma once
// Mountain Car as a TransferDomain (transfer_domain.h): MC2D -> MC3D, transfer by Q-value
// reuse (and MASTER's blend), time measured in environment steps to the paper's threshold.
//   source   the MC2D agent, trained for `source_episodes` while recorded;
//   target   `target_exploration_episodes` random MC3D episodes;
//   search   GAME, GAME-RMHC (search_trials x search_fes) and MASTER;
//   agents   no transfer; Q-value reuse through the hand-coded mapping and through GAME's and
//            GAME-RMHC's best mappings (one agent where they found the same mapping); MASTER's
//            blended agent (blended_q_value_reuse.h: its best state mapping, every source
//            action weighted by 1/MSE of its single action mapping); with `tuning`, each
//            agent's Sarsa settings from the grid on tuning seeds (never trial seeds;
//            mountain_car_config.h), written to tuning/AGENT.json;
//   trials   every agent trained to the threshold (moving average of steps over
//            threshold_window episodes <= threshold_steps), `transfer_trials` trials each;
//            trial k of every agent uses seed + k (common random numbers across agents);
//   summary  Table I with MASTER's score as the paper reports it, the chosen settings and
//            tuning grids, time to threshold, curve shapes, rank-sum tests and H1-H5; then
//            experiments/mountain_car_report.py draws report.md with Figures 1 and 3.

#include <memory>
#include <vector>

#include "experiments/runner/mountain_car_config.h"
#include "experiments/runner/transfer_domain.h"
#include "rl/sarsa_lambda.h"
#include "transfer/target_learning.h"

namespace game {

class MountainCarDomain final : public TransferDomain {
 public:
  explicit MountainCarDomain(MountainCarExperimentConfig config);

  std::string name() const override { return "mountain-car"; }
  nlohmann::json config_json() const override { return config_.to_json(); }
  std::uint64_t seed() const override { return config_.seed; }
  std::string source_agent_file() const override { return "mc2d.agent"; }
  std::string source_task_name() const override { return "mc2d"; }
  std::string target_task_name() const override { return "mc3d"; }
  std::vector<std::string> trial_only_keys() const override {
    return {"transfer_trials", "threshold_steps", "threshold_window", "max_episodes", "curve_episodes", "transfer_sarsa", "tuning"};
  }
  ValueTransfer value_transfer() const override { return {"q-value reuse"}; }
  long double dataset_bytes_bound() const override;
  void make_source(const std::filesystem::path& dataset, const std::filesystem::path& agent, const ExperimentProgress& progress) override;
  std::optional<TargetExploration> target_exploration() const override;
  TrainerOptions models_options() const override;
  std::vector<SearchPlan> searches() const override;
  std::vector<TransferAgent> prepare_agents(const ExperimentData& data, const ExperimentOptions& options,
                                            const ExperimentProgress& progress) override;
  int transfer_trials() const override { return config_.transfer_trials; }
  nlohmann::json run_trial(std::size_t agent, int trial, std::uint64_t seed) const override;
  std::string trial_problem(const nlohmann::json& trial) const override;
  nlohmann::json summarize(const ExperimentData& data, const std::vector<TransferAgent>& agents, const TrialFiles& trials) const override;
  // Q-value reuse through each candidate at transfer_sarsa (no tuning: one setting for all).
  std::vector<TransferAgent> prepare_mapping_agents(const ExperimentData& data, std::vector<TransferAgent> candidates) override;

 private:
  // What a trial of each agent needs beside its identity, parallel to the agents.
  struct Learner {
    std::vector<std::vector<double>> blend;  // [target action][source action]; empty: plain reuse
    SarsaSettings sarsa;
    std::shared_ptr<const TargetStart> start;  // its transfer method's, through its mapping
    nlohmann::json tuning = nullptr;  // its tuning file, when tuned
  };
  std::shared_ptr<const LoadedAgent> load_source(const ExperimentData& data) const;
  void tune(const ExperimentData& data, const std::vector<TransferAgent>& agents, const ExperimentOptions& options,
            const ExperimentProgress& progress);
  nlohmann::json transfer_rows(const ExperimentData& data, const std::vector<TransferAgent>& agents, const TrialFiles& trials) const;
  nlohmann::json curve_shapes(const std::vector<nlohmann::json>& trials) const;

  MountainCarExperimentConfig config_;
  TargetLearningSpec base_learning_;
  std::vector<Learner> learners_;
};

}  // namespace game
