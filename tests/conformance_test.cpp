// The conformance suite (after OpenSpiel's tests/basic_tests.h): every registered task family,
// searcher and transfer method passes the same checks, so a new one gets its tests by
// registering. Families run on their example pair (TaskFamily::example_pair): random play to
// the end, seeds that reproduce, out-of-range actions refused, a learner that runs on it, a
// hand-coded mapping that fits and a default transfer method that starts a target agent.
// Searchers run on a toy fitness: the same seed gives the same result, the budget is kept,
// the counts agree, unknown settings are refused. Transfer methods refuse bad settings naming
// themselves.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "envs/registry.h"
#include "hash_fitness.h"
#include "rl/learning_defaults.h"
#include "rl/sarsa_deciders.h"
#include "search/searcher_factory.h"
#include "test_support.h"
#include "transfer/decider_learning.h"
#include "transfer/transfer_method.h"
#include "util/errors.h"
#include "util/random.h"

namespace game {
namespace {

// ---------------------------------------------------------------------------------------------
// Task families

std::vector<std::string> example_tasks() {
  std::vector<std::string> names;
  for (const TaskFamily* family : task_families()) {
    const auto [source, target] = family->example_pair();
    names.push_back(source);
    names.push_back(target);
  }
  return names;
}

class TaskConformance : public ::testing::TestWithParam<std::string> {};

// What one episode of random play showed: every decision's decider, time and state.
struct Played {
  std::vector<int> deciders;
  std::vector<long> times;
  std::vector<std::vector<double>> states;
  bool truncated = false;
};

Played play_randomly(DecisionProcess& process, std::uint64_t seed, long max_decisions = 200000) {
  Rng rng(seed);
  Played p;
  process.reset(seed);
  long last_time = process.time();
  while (!process.done() && static_cast<long>(p.deciders.size()) < max_decisions) {
    p.deciders.push_back(process.decider());
    p.times.push_back(process.time());
    p.states.push_back(process.state());
    process.act(static_cast<int>(rng.below(static_cast<std::uint64_t>(process.spec().num_actions()))));
    EXPECT_GT(process.time(), last_time) << "a decision must take at least one base step";
    last_time = process.time();
  }
  p.truncated = process.truncated();
  return p;
}

TEST_P(TaskConformance, ItsSpecIsConsistentAndItsFamilyAnswersToIt) {
  const std::string& name = GetParam();
  const TaskFamily& family = task_family(name);
  EXPECT_TRUE(family.has(name));
  const TaskSpec spec = task_spec(name);
  EXPECT_EQ(spec.name, name);
  ASSERT_GT(spec.num_state_variables(), 0);
  ASSERT_GT(spec.num_actions(), 1);
  for (const StateVariable& v : spec.state_variables) {
    EXPECT_FALSE(v.name.empty());
    EXPECT_LT(v.low, v.high) << v.name;
  }
  const std::string kind = family.kind();
  EXPECT_TRUE(kind == "mdp" || kind == "smdp") << kind;
  EXPECT_EQ(std::string(family.info(name).at("kind").get<std::string>()), kind);
  const std::unique_ptr<DecisionProcess> process = make_decision_process(name);
  EXPECT_EQ(process->spec().name, name);
  EXPECT_EQ(std::string(process->kind()), kind);
  EXPECT_GE(process->num_deciders(), 1);
  // A task of one decider a step has the single-agent interface too; the others refuse it.
  if (kind == "mdp") {
    EXPECT_EQ(process->num_deciders(), 1);
    EXPECT_NE(make_environment(name), nullptr);
  } else {
    EXPECT_GT(process->seconds_per_step(), 0.0);
  }
  const LearningDefaults d = learning_defaults(spec);
  EXPECT_EQ(d.tile_coding.num_variables(), spec.num_state_variables());
}

TEST_P(TaskConformance, RandomPlayReachesTheEndWithConsistentCounts) {
  const std::unique_ptr<DecisionProcess> process = make_decision_process(GetParam());
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Played p = play_randomly(*process, seed);
    ASSERT_TRUE(process->done()) << "seed " << seed << ": no end within 200000 decisions";
    ASSERT_FALSE(p.deciders.empty());
    for (std::size_t i = 0; i < p.deciders.size(); ++i) {
      EXPECT_GE(p.deciders[i], 0);
      EXPECT_LT(p.deciders[i], process->num_deciders());
      EXPECT_EQ(p.states[i].size(), static_cast<std::size_t>(process->spec().num_state_variables()));
      for (double x : p.states[i]) EXPECT_TRUE(std::isfinite(x));
    }
    EXPECT_EQ(process->decider(), -1) << "no decider once the episode is over";
    std::vector<double> view;
    process->observe(0, view);
    EXPECT_EQ(view.size(), static_cast<std::size_t>(process->spec().num_state_variables()));
    EXPECT_THROW(process->act(0), InputError) << "an action after the end";
  }
}

TEST_P(TaskConformance, TheSameSeedGivesTheSameEpisodeAndOthersOthers) {
  const std::unique_ptr<DecisionProcess> a = make_decision_process(GetParam()), b = make_decision_process(GetParam());
  const Played first = play_randomly(*a, 7), again = play_randomly(*b, 7);
  EXPECT_EQ(first.deciders, again.deciders);
  EXPECT_EQ(first.times, again.times);
  EXPECT_EQ(first.states, again.states);
  bool differs = false;
  for (std::uint64_t seed = 8; seed <= 10 && !differs; ++seed) differs = play_randomly(*b, seed).states != first.states;
  EXPECT_TRUE(differs) << "seeds 8-10 all repeat seed 7's episode";
}

TEST_P(TaskConformance, ActionsOutOfRangeAreRefused) {
  const std::unique_ptr<DecisionProcess> process = make_decision_process(GetParam());
  process->reset(1);
  EXPECT_THROW(process->act(process->spec().num_actions()), InputError);
  EXPECT_THROW(process->act(-1), InputError);
}

TEST_P(TaskConformance, TheGenericLearnerLearnsOnIt) {
  const std::unique_ptr<DecisionProcess> process = make_decision_process(GetParam());
  const LearningDefaults d = learning_defaults(process->spec());
  for (const bool shared : {false, true}) {
    SarsaDeciders deciders(*process, d.tile_coding, d.sarsa, shared, 3);
    DeciderLearningSpec spec;
    spec.hours = 1000;  // the episode cap ends it
    spec.max_episodes = 3;
    const DeciderLearningResult r = learn_deciders(*process, deciders, spec, 5);
    EXPECT_EQ(r.seconds.size(), 3u);
    EXPECT_EQ(deciders.weight_sets().size(), shared ? 1u : static_cast<std::size_t>(process->num_deciders()));
    bool learned = false;
    for (const SarsaLambda* set : deciders.weight_sets())
      for (double w : set->weights()) learned |= w != 0;
    EXPECT_TRUE(learned) << "shared " << shared << ": three episodes changed no weight";
  }
}

INSTANTIATE_TEST_SUITE_P(EveryFamilysExamples, TaskConformance, ::testing::ValuesIn(example_tasks()),
                         [](const ::testing::TestParamInfo<std::string>& param) { return game::testing::test_name(param.param); });

class FamilyConformance : public ::testing::TestWithParam<const TaskFamily*> {};

// The family's hand-coded mapping fits its pair, and its default transfer method starts a
// target agent from a source agent through it, with finite values.
TEST_P(FamilyConformance, ItsHandCodedMappingAndDefaultMethodCarryASourceAgentOver) {
  const TaskFamily& family = *GetParam();
  const auto [source_name, target_name] = family.example_pair();
  EXPECT_EQ(&task_family(source_name), &family);
  EXPECT_EQ(&task_family(target_name), &family);
  const TaskSpec source = task_spec(source_name), target = task_spec(target_name);
  const IntertaskMapping mapping = hand_coded_mapping(source, target);
  EXPECT_NO_THROW(mapping.validate(MappingSpace::between(source, target)));

  auto loaded = std::make_shared<LoadedAgent>();
  loaded->info.task = source;
  loaded->agent = game::testing::agent_from_defaults(source, 1);
  Rng rng(2);
  for (double& w : loaded->agent->mutable_weights()) w = rng.uniform(-1, 1);
  const std::unique_ptr<TransferMethod> method = make_transfer_method(family.default_transfer_method());
  ASSERT_TRUE(method->uses_mapping());
  const QPrior values = method->values(loaded, target, mapping);
  const std::vector<double> s(static_cast<std::size_t>(target.num_state_variables()), 0.5);
  std::vector<double> out(static_cast<std::size_t>(target.num_actions()));
  values(s.data(), out.data());
  bool any = false;
  for (double q : out) {
    EXPECT_TRUE(std::isfinite(q));
    any |= q != 0;
  }
  EXPECT_TRUE(any) << "the transferred values are all zero";
}

// `game env rollout`'s seam: every fixed policy of the family (the default first, "random"
// among them) plays the example target task to the end with the family's recorder, which adds
// an object's fields or none; a trace is written or refused, never half-made; an unknown
// policy is refused by name.
TEST_P(FamilyConformance, ItsFixedPoliciesPlayItsTaskToTheEndThroughItsRecorder) {
  const TaskFamily& family = *GetParam();
  const std::string task = family.example_pair().second;
  const std::vector<std::string> policies = family.fixed_policies();
  ASSERT_FALSE(policies.empty());
  EXPECT_NE(std::find(policies.begin(), policies.end(), "random"), policies.end());
  const std::unique_ptr<DecisionProcess> process = make_decision_process(task);
  for (const std::string& name : policies) {
    SCOPED_TRACE(name);
    const std::unique_ptr<DecisionPolicy> policy = family.fixed_policy(name, *process, 3);
    const std::unique_ptr<RolloutRecorder> recorder = family.rollout_recorder(*process, nullptr);
    DecisionPolicy& acting = recorder->policy(*policy);
    for (int e = 0; e < 2; ++e) {
      recorder->begin_episode(e);
      const DecisionEpisode r = run_decision_episode(*process, acting, derive_seed(4, static_cast<std::uint64_t>(e)));
      recorder->end_episode();
      EXPECT_TRUE(process->done());
      EXPECT_GT(r.decisions, 0);
      EXPECT_GT(r.time, 0);
    }
    nlohmann::json summary = nlohmann::json::object();
    recorder->add_summary(summary);
    EXPECT_TRUE(summary.is_object());
  }
  std::ostringstream trace;
  try {
    const std::unique_ptr<RolloutRecorder> recorder = family.rollout_recorder(*process, &trace);
    const std::unique_ptr<DecisionPolicy> policy = family.fixed_policy("random", *process, 3);
    recorder->begin_episode(0);
    run_decision_episode(*process, recorder->policy(*policy), 5);
    recorder->end_episode();
    EXPECT_FALSE(trace.str().empty()) << "a family that takes a trace writes one";
  } catch (const InputError&) {
    EXPECT_TRUE(trace.str().empty()) << "a trace refused is not begun";
  }
  EXPECT_THROW(family.fixed_policy("no-such-policy", *process, 3), InputError);
}

INSTANTIATE_TEST_SUITE_P(EveryFamily, FamilyConformance, ::testing::ValuesIn(task_families()),
                         [](const ::testing::TestParamInfo<const TaskFamily*>& param) { return "family_of_" + game::testing::test_name(param.param->example_pair().first); });

// ---------------------------------------------------------------------------------------------
// Searchers

class SearcherConformance : public ::testing::TestWithParam<std::string> {};

constexpr MappingSpace kToySpace{5, 3, 4, 3};  // 3^5 x 3^4 mappings: MASTER's whole space is small

TEST_P(SearcherConformance, TheSameSeedGivesTheSameResultWithinTheBudget) {
  const std::unique_ptr<Searcher> searcher = make_searcher(GetParam());
  EXPECT_FALSE(searcher->name().empty());
  const long budget = 120;
  testing::HashFitness f1(kToySpace), f2(kToySpace);
  const SearchResult a = searcher->run(f1, budget, 11), b = searcher->run(f2, budget, 11);
  EXPECT_EQ(a.best, b.best);
  EXPECT_EQ(a.fitness, b.fitness);
  EXPECT_EQ(a.fes, b.fes);
  EXPECT_EQ(a.trace, b.trace);
  EXPECT_NO_THROW(a.best.validate(kToySpace));
  // The counts agree: its best is what the fitness gives it, found within what it spent.
  testing::HashFitness check(kToySpace);
  EXPECT_DOUBLE_EQ(check.fitness(a.best), a.fitness);
  EXPECT_GT(a.fes, 0);
  EXPECT_LE(a.fes_to_best, a.fes);
  EXPECT_LE(a.comparisons_to_best, a.comparisons);
  EXPECT_LE(a.network_tuples_to_best, a.network_tuples);
  if (!searcher->deterministic()) {
    EXPECT_LE(a.fes, budget);
  }
  EXPECT_EQ(a.trace.size(), static_cast<std::size_t>(a.fes));
  if (searcher->ranks_by_fitness()) {
    for (std::size_t i = 1; i < a.trace.size(); ++i) EXPECT_GE(a.trace[i], a.trace[i - 1]) << "the best so far fell at FE " << i + 1;
  }
  if (!a.trace.empty()) {
    EXPECT_EQ(a.trace.back(), a.fitness);
  }
}

TEST_P(SearcherConformance, UnknownSettingsAreRefusedNamingTheKey) {
  const std::string e = game::testing::message_of<InputError>([&] { make_searcher(GetParam(), {{"no_such_key", 1}}); });
  EXPECT_NE(e.find("no_such_key"), std::string::npos) << e;
  EXPECT_THROW(make_searcher(GetParam(), nlohmann::json::array()), InputError);
}

INSTANTIATE_TEST_SUITE_P(EverySearcher, SearcherConformance, ::testing::ValuesIn(searcher_names()),
                         [](const ::testing::TestParamInfo<std::string>& param) { return game::testing::test_name(param.param); });

// ---------------------------------------------------------------------------------------------
// Transfer methods

class TransferMethodConformance : public ::testing::TestWithParam<std::string> {};

TEST_P(TransferMethodConformance, BadSettingsAreRefusedNamingTheMethod) {
  const std::string& name = GetParam();
  const std::string unknown = game::testing::message_of<InputError>([&] { make_transfer_method(name, {{"no_such_key", 1}}); });
  EXPECT_NE(unknown.find(name + " settings: unknown key 'no_such_key'"), std::string::npos) << unknown;
  const std::string not_object = game::testing::message_of<InputError>([&] { make_transfer_method(name, nlohmann::json::array()); });
  EXPECT_NE(not_object.find(name + " settings: the config is a JSON object"), std::string::npos) << not_object;
}

INSTANTIATE_TEST_SUITE_P(EveryTransferMethod, TransferMethodConformance, ::testing::ValuesIn(transfer_method_names()),
                         [](const ::testing::TestParamInfo<std::string>& param) { return game::testing::test_name(param.param); });

}  // namespace
}  // namespace game
