#pragma once
// Keepaway as a TransferDomain (transfer_domain.h): 3v2 -> 4v3 as the paper runs it, transfer
// by CMAC weight initialisation, time measured in simulated hours to the threshold.
//   source   the 3v2 keepers learn for `source_hours` while every transition is recorded
//            (the authors' per-cycle miner by default), and are saved for the transfer;
//   target   `target_episodes` episodes of random 4v3 keepers;
//   search   the configured searchers (GAME and GAME-RMHC at the paper's settings), each
//            search_trials x search_fes; MASTER is refused with its cost;
//   agents   no transfer; CMAC weight transfer through the hand-coded mapping and through each
//            searcher's best mapping (one agent per distinct mapping); the paper's control,
//            weights drawn at random from the source agent's;
//   trials   the 4v3 keepers learn until the mean episode over threshold_window episodes
//            exceeds threshold_seconds, or max_hours of simulated time ("never reached");
//   summary  Table II beside the paper's, times to threshold in simulated hours, jump starts,
//            rank-sum tests and H1-H5 in the paper's words (keepaway_summary.cpp).

#include <memory>
#include <vector>

#include "experiments/runner/keepaway_config.h"
#include "experiments/runner/transfer_domain.h"
#include "rl/agent_file.h"

namespace game {

// The transfer methods of the Keepaway agents, as TransferAgent::method names them.
namespace keepaway_methods {
inline constexpr const char* kCmacWeights = "cmac weights";
inline constexpr const char* kRandomWeights = "random weights";
}  // namespace keepaway_methods

class KeepawayDomain final : public TransferDomain {
 public:
  explicit KeepawayDomain(KeepawayExperimentConfig config);

  std::string name() const override { return "keepaway"; }
  nlohmann::json config_json() const override { return config_.to_json(); }
  std::uint64_t seed() const override { return config_.seed; }
  std::string source_agent_file() const override { return "source.agent"; }
  std::string source_task_name() const override { return config_.source_env; }
  std::string target_task_name() const override { return config_.target_env; }
  std::vector<std::string> trial_only_keys() const override {
    return {"trial_agents", "transfer_trials", "threshold_seconds", "threshold_window", "max_hours", "weight_scale", "curve_step_hours"};
  }
  ValueTransfer value_transfer() const override { return {keepaway_methods::kCmacWeights, method_settings()}; }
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
  // CMAC weight transfer through each candidate.
  std::vector<TransferAgent> prepare_mapping_agents(const ExperimentData& data, std::vector<TransferAgent> candidates) override;

 private:
  nlohmann::json agent_settings() const;
  nlohmann::json method_settings() const;  // the CMAC methods' settings (transfer/transfer_method.h)
  void load_source(const ExperimentData& data);
  KeepawayExperimentConfig config_;
  std::vector<TransferAgent> agents_;
  std::shared_ptr<const LoadedAgent> source_agent_;
};

}  // namespace game
