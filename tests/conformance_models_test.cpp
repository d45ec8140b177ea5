// The conformance suite's parts that need transition networks (conformance_test.cpp has the
// families, searchers and transfer methods). Every offline objective, on a small Mountain Car
// problem: its space is the tasks', the same seed gives the same scores, a batch scores as one
// at a time, a missing input is refused. Every experiment domain: its shipped default config
// makes it, an unknown key is refused naming it and the file, --seed is taken, its own
// config_json reads back, and it names registered tasks and trial-only keys it has.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "envs/registry.h"
#include "experiments/runner/domain_registry.h"
#include "objectives/objective_factory.h"
#include "small_mountain_car_problem.h"
#include "test_support.h"
#include "util/errors.h"
#include "util/json_text.h"

namespace game {
namespace {

// ---------------------------------------------------------------------------------------------
// Offline objectives

class ObjectiveConformance : public ::testing::TestWithParam<std::string> {};

struct ObjectiveFixture {
  const testing::SmallMountainCarProblem& problem = testing::small_mountain_car_problem();
  std::shared_ptr<const TransferredValues> transfer;
  ObjectiveSettings settings;

  ObjectiveFixture() {
    auto source = std::make_shared<LoadedAgent>();
    source->info.task = problem.source_data.task;
    source->agent = testing::agent_from_defaults(source->info.task, 1);
    Rng rng(5);
    for (double& w : source->agent->mutable_weights()) w = rng.uniform(-3, 0);
    transfer = std::make_shared<const TransferredValues>(source, problem.bank.bank.task(), task_family("mc3d").default_transfer_method());
    settings.value_tuples = 200;
    settings.rollout_starts = 4;
    settings.rollout_horizon = 40;
    settings.seed = 3;
  }
  ObjectiveInputs inputs(bool with_target = true) const {
    return {problem.bank.bank, problem.source_data, with_target ? &problem.target_data : nullptr, with_target ? transfer : nullptr};
  }
};

TEST_P(ObjectiveConformance, ItsScoresReproduceAndABatchScoresAsOneAtATime) {
  const ObjectiveFixture fx;
  const auto a = make_objective(GetParam(), fx.inputs(), fx.settings), b = make_objective(GetParam(), fx.inputs(), fx.settings);
  const TaskSpec& source = fx.problem.source_data.task;
  const TaskSpec& target = fx.problem.bank.bank.task();
  EXPECT_EQ(a->space(), MappingSpace::between(source, target));
  const IntertaskMapping hand = hand_coded_mapping(source, target);
  const IntertaskMapping other{{1, 1, 0, 0}, {0, 0, 2, 1, 1}};
  const double f_hand = a->fitness(hand), f_other = a->fitness(other);
  EXPECT_TRUE(std::isfinite(f_hand) && std::isfinite(f_other)) << f_hand << " " << f_other;
  EXPECT_EQ(b->fitness(hand), f_hand);
  EXPECT_EQ(b->fitness(other), f_other);
  const auto c = make_objective(GetParam(), fx.inputs(), fx.settings);
  EXPECT_EQ(c->fitness_batch({other, hand}), (std::vector<double>{f_other, f_hand}));
}

TEST_P(ObjectiveConformance, AMissingInputIsRefused) {
  const ObjectiveFixture fx;
  if (objective_needs_transfer(GetParam())) {
    EXPECT_THROW(make_objective(GetParam(), fx.inputs(/*with_target=*/false), fx.settings), InputError);
  } else {
    EXPECT_NO_THROW(make_objective(GetParam(), fx.inputs(/*with_target=*/false), fx.settings));
  }
}

INSTANTIATE_TEST_SUITE_P(EveryObjective, ObjectiveConformance, ::testing::ValuesIn(objective_names()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return game::testing::test_name(p.param); });

TEST(ObjectiveConformance, AnUnknownNameIsRefusedListingTheKnownOnes) {
  const ObjectiveFixture fx;
  const std::string e = game::testing::message_of<InputError>([&] { make_objective("fitnes", fx.inputs(), fx.settings); });
  for (const std::string& name : objective_names()) EXPECT_NE(e.find(name), std::string::npos) << e;
}

// ---------------------------------------------------------------------------------------------
// Experiment domains

class DomainConformance : public ::testing::TestWithParam<std::string> {};

nlohmann::json default_config(const DomainEntry& entry) { return read_json_file(std::string(GAME_SOURCE_DIR) + "/" + entry.default_config); }

TEST_P(DomainConformance, ItsDefaultConfigMakesItAndItReadsBackItsOwnConfig) {
  const DomainEntry& entry = find_domain(GetParam());
  const auto domain = entry.make(default_config(entry), entry.default_config, std::nullopt);
  EXPECT_EQ(domain->name(), entry.name);
  EXPECT_NO_THROW(task_family(domain->source_task_name()));
  EXPECT_NO_THROW(task_family(domain->target_task_name()));
  const nlohmann::json own = domain->config_json();
  for (const std::string& key : domain->trial_only_keys()) EXPECT_TRUE(own.contains(key)) << key;
  const auto again = entry.make(own, "config_json()", std::nullopt);
  EXPECT_EQ(again->config_json(), own);
  EXPECT_EQ(entry.make(own, "config_json()", 4242)->seed(), 4242u);
}

TEST_P(DomainConformance, AnUnknownKeyIsRefusedNamingItAndTheFile) {
  const DomainEntry& entry = find_domain(GetParam());
  nlohmann::json config = default_config(entry);
  config["no_such_key"] = 1;
  const std::string e = game::testing::message_of<InputError>([&] { entry.make(config, "edited.json", std::nullopt); });
  EXPECT_NE(e.find("edited.json"), std::string::npos) << e;
  EXPECT_NE(e.find("no_such_key"), std::string::npos) << e;
}

INSTANTIATE_TEST_SUITE_P(EveryDomain, DomainConformance, ::testing::ValuesIn(domain_names()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return game::testing::test_name(p.param); });

}  // namespace
}  // namespace game
