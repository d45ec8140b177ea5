// Transfer methods by name (transfer/transfer_method.h): each registered method starts a target
// agent exactly as the function it wraps does, its values are those of a fresh target agent so
// started, a method registered from outside is made by name, and unknown names and bad
// settings are refused naming what is known.

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "envs/registry.h"
#include "rl/learning_defaults.h"
#include "rl/tile_coder.h"
#include "test_support.h"
#include "transfer/blended_q_value_reuse.h"
#include "transfer/cmac_weight_transfer.h"
#include "transfer/q_value_reuse.h"
#include "transfer/random_weight_control.h"
#include "transfer/transfer_method.h"
#include "util/errors.h"
#include "util/random.h"
#include "util/seed_streams.h"

namespace game {
namespace {

std::unique_ptr<SarsaLambda> fresh_agent(const TaskSpec& task) { return game::testing::agent_from_defaults(task, 1); }

// A source agent file's contents: `sets` weight sets of random weights, a third of them left at
// zero (tiles never visited, which the jmlr2007 rule fills with the learned average).
std::shared_ptr<const LoadedAgent> source_agent(const std::string& task_name, int sets, std::uint64_t seed) {
  auto loaded = std::make_shared<LoadedAgent>();
  loaded->info.task = task_spec(task_name);
  Rng rng(seed);
  for (int k = 0; k < sets; ++k) {
    auto agent = fresh_agent(loaded->info.task);
    for (double& w : agent->mutable_weights()) w = rng.uniform() < 1.0 / 3 ? 0.0 : rng.uniform(-2, 2);
    if (k == 0)
      loaded->agent = std::move(agent);
    else
      loaded->others.push_back(std::move(agent));
  }
  return loaded;
}

std::vector<double> random_state(const TaskSpec& task, Rng& rng) {
  std::vector<double> s(static_cast<std::size_t>(task.num_state_variables()));
  for (double& x : s) x = rng.uniform();
  return s;
}

std::vector<double> values_of(const QPrior& values, const std::vector<double>& state, int actions) {
  std::vector<double> out(static_cast<std::size_t>(actions));
  values(state.data(), out.data());
  return out;
}

std::vector<double> values_of(const SarsaLambda& agent, const std::vector<double>& state) {
  std::vector<double> out(static_cast<std::size_t>(agent.num_actions()));
  agent.q_values(state.data(), out.data());
  return out;
}

TEST(TransferMethods, TheRegistryNamesTheBuiltInMethodsAndRefusesOthers) {
  const std::vector<std::string> names = transfer_method_names();
  const std::vector<std::string> built_in{"none", "q-value reuse", "master blend", "cmac weights", "random weights"};
  ASSERT_GE(names.size(), built_in.size());
  EXPECT_EQ(std::vector<std::string>(names.begin(), names.begin() + static_cast<std::ptrdiff_t>(built_in.size())), built_in);
  const std::string e = game::testing::message_of<InputError>([] { make_transfer_method("q-value-reuse"); });
  EXPECT_NE(e.find("unknown transfer method 'q-value-reuse' (known: none, q-value reuse, master blend, cmac weights, random weights"),
            std::string::npos)
      << e;
  // Every family's default method is registered.
  for (const char* task : {"mc3d", "keepaway-4v3"}) EXPECT_NO_THROW(make_transfer_method(task_family(task).default_transfer_method())) << task;
}

TEST(TransferMethods, RefuseUnknownKeysAndBadValuesNamingThem) {
  const auto refusal = [](const char* method, const nlohmann::json& settings) {
    return game::testing::message_of<InputError>([&] { make_transfer_method(method, settings); });
  };
  EXPECT_NE(refusal("q-value reuse", {{"weight_scale", 2}}).find("q-value reuse settings: unknown key 'weight_scale' (it takes none)"), std::string::npos);
  EXPECT_NE(refusal("cmac weights", {{"scale", 2}}).find("cmac weights settings: unknown key 'scale' (known: cmac_transfer, weight_scale)"), std::string::npos);
  EXPECT_NE(refusal("none", nlohmann::json::array()).find("none settings: the config is a JSON object, got []"), std::string::npos);
  EXPECT_NE(refusal("cmac weights", {{"cmac_transfer", "average"}}).find("cmac weights settings: 'cmac_transfer' must be one of copy, jmlr2007, got \"average\""),
            std::string::npos);
  EXPECT_NE(refusal("random weights", {{"weight_scale", "big"}}).find("random weights settings: 'weight_scale' must be a number in [0, "), std::string::npos);
  EXPECT_NE(refusal("cmac weights", {{"weight_scale", -0.5}}).find("'weight_scale' must be a number in [0, 1.7976931348623157e+308], got -0.5"), std::string::npos);
  EXPECT_NE(refusal("master blend", nlohmann::json::object()).find("master blend settings: 'blend'"), std::string::npos);
  EXPECT_NE(refusal("master blend", {{"blend", "even"}}).find("'blend' must be rows of numbers"), std::string::npos);
}

// Keepaway 3v2 -> 4v3 by the hand-coded mapping, three source keepers, two target keepers.
TEST(TransferMethods, TheCmacMethodsWriteWhatTheirFunctionsWrite) {
  const auto source = source_agent("keepaway-3v2", 3, 5);
  const TaskSpec target = task_spec("keepaway-4v3");
  const IntertaskMapping mapping = hand_coded_mapping(source->info.task, target);
  for (const std::string rule : {"jmlr2007", "copy"}) {
    const nlohmann::json settings = {{"cmac_transfer", rule}, {"weight_scale", 0.5}};
    const auto by_method = [&](const char* method, const IntertaskMapping* through, std::uint64_t seed) {
      std::vector<std::unique_ptr<SarsaLambda>> keepers;
      for (int k = 0; k < 2; ++k) keepers.push_back(fresh_agent(target));
      make_transfer_method(method, settings)->prepare(source, target, through)->apply({keepers[0].get(), keepers[1].get()}, seed);
      return keepers;
    };
    std::unique_ptr<SarsaLambda> a = fresh_agent(target), b = fresh_agent(target);
    transfer_cmac_weights(source->weight_sets(), mapping, {a.get(), b.get()}, parse_cmac_transfer(rule), 0.5);
    const auto transferred = by_method("cmac weights", &mapping, 9);
    EXPECT_EQ(transferred[0]->weights(), a->weights()) << rule;
    EXPECT_EQ(transferred[1]->weights(), b->weights()) << rule;

    // The control draws from the trial seed's own stream, as the Keepaway trials always did.
    sample_source_weights(source->weight_sets(), {a.get(), b.get()}, parse_cmac_transfer(rule), derive_seed(9, seed_streams::kRandomWeights), 0.5);
    const auto drawn = by_method("random weights", nullptr, 9);
    EXPECT_EQ(drawn[0]->weights(), a->weights()) << rule;
    EXPECT_EQ(drawn[1]->weights(), b->weights()) << rule;
    EXPECT_NE(by_method("random weights", nullptr, 10)[0]->weights(), a->weights()) << rule;

    // Its values: a fresh target agent started by the method, read before any learning.
    const QPrior values = make_transfer_method("cmac weights", settings)->values(source, target, mapping);
    Rng rng(2);
    for (int i = 0; i < 20; ++i) {
      const std::vector<double> s = random_state(target, rng);
      EXPECT_EQ(values_of(values, s, target.num_actions()), values_of(*transferred[0], s)) << rule << " state " << i;
    }
  }
  // A mapping that does not fit the tasks is refused when the start is made.
  const IntertaskMapping reversed = hand_coded_mapping(source->info.task, source->info.task);
  EXPECT_THROW(make_transfer_method("cmac weights")->prepare(source, target, &reversed), InputError);
}

// Mountain Car 2D -> 3D: the reuse methods give every weight set their wrapped prior, and a
// target agent started by them acts on the source values alone (its own weights are zero).
TEST(TransferMethods, TheReuseMethodsGiveTheirWrappedPriors) {
  const auto source = source_agent("mc2d", 1, 3);
  const TaskSpec target = task_spec("mc3d");
  const IntertaskMapping mapping = hand_coded_mapping(source->info.task, target);
  const std::shared_ptr<const SarsaLambda> first(source, source->agent.get());
  const QValueReuse reuse(first, source->info.task, target, mapping);
  const std::vector<std::vector<double>> blend{{0.5, 0.25, 0.25}, {0, 1, 0}, {0.2, 0.3, 0.5}, {1, 0, 0}, {0, 0, 1}};
  const BlendedQValueReuse blended(first, source->info.task, target, mapping.state, blend);
  std::unique_ptr<SarsaLambda> plain = fresh_agent(target), mixed = fresh_agent(target), none = fresh_agent(target);
  make_transfer_method("q-value reuse")->prepare(source, target, &mapping)->apply({plain.get()}, 1);
  make_transfer_method("master blend", {{"blend", blend}})->prepare(source, target, &mapping)->apply({mixed.get()}, 1);
  make_transfer_method("none")->prepare(source, target, nullptr)->apply({none.get()}, 1);
  const QPrior values = make_transfer_method("q-value reuse")->values(source, target, mapping);
  Rng rng(4);
  for (int i = 0; i < 50; ++i) {
    const std::vector<double> s = random_state(target, rng);
    std::vector<double> expected(static_cast<std::size_t>(target.num_actions())), expected_blend = expected;
    reuse(s.data(), expected.data());
    blended(s.data(), expected_blend.data());
    EXPECT_EQ(values_of(*plain, s), expected) << "state " << i;
    EXPECT_EQ(values_of(values, s, target.num_actions()), expected) << "state " << i;
    EXPECT_EQ(values_of(*mixed, s), expected_blend) << "state " << i;
    EXPECT_EQ(values_of(*none, s), std::vector<double>(expected.size(), 0.0)) << "state " << i;
  }
  EXPECT_FALSE(make_transfer_method("none")->uses_mapping());
  EXPECT_FALSE(make_transfer_method("random weights")->uses_mapping());
  EXPECT_TRUE(make_transfer_method("q-value reuse")->uses_mapping());
}

// A method from outside the library (a test, a plug-in) is one register_transfer_method call.
class ConstantStart final : public TargetStart {
 public:
  explicit ConstantStart(double w) : w_(w) {}
  void apply(const std::vector<SarsaLambda*>& targets, std::uint64_t) const override {
    for (SarsaLambda* t : targets)
      for (double& w : t->mutable_weights()) w = w_;
  }

 private:
  double w_;
};

class ConstantWeights final : public TransferMethod {
 public:
  explicit ConstantWeights(double w) : w_(w) {}
  bool uses_mapping() const override { return false; }
  std::shared_ptr<const TargetStart> prepare(std::shared_ptr<const LoadedAgent>, const TaskSpec&, const IntertaskMapping*) const override {
    return std::make_shared<const ConstantStart>(w_);
  }

 private:
  double w_;
};

TEST(TransferMethods, OneRegistrationMakesAMethodByName) {
  register_transfer_method("test constant weights", [](const nlohmann::json& s) { return std::make_unique<ConstantWeights>(s.value("w", 0.0)); });
  EXPECT_EQ(transfer_method_names().back(), "test constant weights");
  const auto source = source_agent("mc2d", 1, 3);
  const TaskSpec target = task_spec("mc3d");
  std::unique_ptr<SarsaLambda> agent = fresh_agent(target);
  make_transfer_method("test constant weights", {{"w", 0.25}})->prepare(source, target, nullptr)->apply({agent.get()}, 0);
  for (double w : agent->weights()) ASSERT_EQ(w, 0.25);
  // Its values by the default: a fresh agent so started (a value sums one weight per tiling).
  const QPrior values = make_transfer_method("test constant weights", {{"w", 0.25}})->values(source, target, hand_coded_mapping(source->info.task, target));
  Rng rng(1);
  const std::vector<double> s = random_state(target, rng);
  EXPECT_EQ(values_of(values, s, target.num_actions()), values_of(*agent, s));
  EXPECT_THROW(register_transfer_method("test constant weights", nullptr), ProgrammingError);
  EXPECT_THROW(register_transfer_method("q-value reuse", nullptr), ProgrammingError);
}

}  // namespace
}  // namespace game
