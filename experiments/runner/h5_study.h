#pragma once
// The H5 study as a TransferDomain over another domain (`game experiment h5 --domain D`): does
// an offline score of a mapping predict the benefit of transferring through it?
//   source, target, models, search   the domain's own stages, or with `from` (a finished run
//            folder of `game experiment D`) its files copied in: d_source.pt, the source agent,
//            d_target.pt, models.pt (and models.report.json), search/NAME.json;
//   agents   first each of `search_objectives` searched by `search_searcher`
//            (OUT/search/objective-NAME.json), its best mapping a candidate; then the
//            candidates (h5_candidates.h, OUT/candidates.json) through the domain's own
//            transfer method (TransferDomain::prepare_mapping_agents), and every offline score
//            of every candidate (objectives/objective_factory.h, OUT/scores.json);
//   trials   `trials` transfer trials per candidate, common random numbers across candidates
//            (OUT/transfer/CANDIDATE/trial-NNN.json: resumable, one file each);
//   summary  per candidate its scores and benefits (h5_benefits.h), OUT/h5.csv; per (score,
//            benefit) Spearman's rho with a bootstrap 95% interval (stats/bootstrap.h); the
//            score that best predicts time to threshold; with "rerank", online re-ranking of
//            each score's top k, simulated on the candidates' trials (h5_config.h); the
//            searched objectives' mappings tested against the hand-coded one and the paper
//            fitness's (rank-sum on time to threshold).

#include <memory>
#include <string>

#include "experiments/runner/h5_benefits.h"
#include "experiments/runner/h5_config.h"
#include "experiments/runner/transfer_domain.h"
#include "objectives/objective_factory.h"

namespace game {
class TransferTests;
}

namespace game {

class H5Study final : public TransferDomain {
 public:
  // `from`: empty, or a run folder of `domain` whose files the study starts from.
  // `benefit`: how the domain's trials measure up (its registry entry, domain_registry.h).
  H5Study(std::unique_ptr<TransferDomain> domain, DomainBenefit benefit, H5Config config, std::string from);

  std::string name() const override { return "h5-" + domain_->name(); }
  nlohmann::json config_json() const override;
  std::uint64_t seed() const override { return domain_->seed(); }
  std::string source_agent_file() const override { return domain_->source_agent_file(); }
  ValueTransfer value_transfer() const override { return domain_->value_transfer(); }
  void make_source(const std::filesystem::path& dataset, const std::filesystem::path& agent, const ExperimentProgress& progress) override;
  std::optional<TargetExploration> target_exploration() const override;
  TransitionDataset make_target(const ExperimentProgress& progress) override;
  TrainerOptions models_options() const override { return domain_->models_options(); }
  std::vector<SearchPlan> searches() const override { return domain_->searches(); }
  std::vector<TransferAgent> prepare_agents(const ExperimentData& data, const ExperimentOptions& options,
                                            const ExperimentProgress& progress) override;
  int transfer_trials() const override { return config_.trials; }
  std::uint64_t trial_seed(int trial) const override { return domain_->trial_seed(trial); }
  nlohmann::json run_trial(std::size_t agent, int trial, std::uint64_t seed) const override { return domain_->run_trial(agent, trial, seed); }
  std::string trial_problem(const nlohmann::json& trial) const override { return domain_->trial_problem(trial); }
  std::vector<std::string> trial_only_keys() const override { return domain_->trial_only_keys(); }
  std::string source_task_name() const override { return domain_->source_task_name(); }
  std::string target_task_name() const override { return domain_->target_task_name(); }
  nlohmann::json summarize(const ExperimentData& data, const std::vector<TransferAgent>& agents, const TrialFiles& trials) const override;

  TransferDomain& domain() { return *domain_; }
  const H5Config& config() const { return config_; }

 private:
  // The summary's parts: one row per candidate (scores, benefits, times) written to OUT/h5.csv
  // too; each score's Spearman against each benefit; the searched objectives' mappings tested.
  struct CandidateTable;
  CandidateTable candidate_table(const ExperimentData& data, const std::vector<TransferAgent>& agents, const TrialFiles& trials,
                                 const std::vector<std::string>& objectives) const;
  nlohmann::json correlation_rows(const CandidateTable& table, const std::vector<std::string>& objectives) const;
  nlohmann::json searched_rows(const std::vector<TransferAgent>& agents, const std::string& best, const std::string& paper,
                               TransferTests& tests) const;
  nlohmann::json rerank_rows(const std::vector<TransferAgent>& agents, const TrialFiles& trials, const std::vector<std::string>& objectives) const;

  std::unique_ptr<TransferDomain> domain_;
  DomainBenefit benefit_;
  H5Config config_;
  std::string from_;
  BenefitSpec benefits_;
  nlohmann::json scores_;  // OUT/scores.json
};

// What make_objective needs for this study: the source agent's values through the domain's
// transfer method (search_objectives.h), the datasets, the config's settings.
struct StudyObjectives {
  std::shared_ptr<const TransferredValues> transfer;
  ObjectiveInputs inputs;
  ObjectiveSettings settings;
};
StudyObjectives study_objectives(const ExperimentData& data, const TransferDomain& domain, const H5Config& config, int threads);

// Every objective's score of `agents`' mappings: {"objectives": [names], "scores": {agent: {objective: value}}}.
nlohmann::json score_candidates(const StudyObjectives& objectives, const std::vector<TransferAgent>& agents, const ExperimentProgress& progress);

}  // namespace game
