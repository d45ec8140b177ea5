#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>

#include <torch/script.h>
#include <torch/serialize.h>
#include <torch/torch.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "data/dataset_file.h"
#include "data/dataset_tensors.h"
#include "models/bank_file.h"
#include "models/transition_trainer.h"
#include "child_support.h"
#include "test_support.h"
#include "util/atomic_file.h"
#include "util/errors.h"

namespace game {
namespace {

using testing::ScratchDir;

GridSpec small_grid() {
  GridSpec grid;
  grid.hidden_layers = {{8}, {4, 4}};
  grid.activations = {Activation::Tanh, Activation::Relu};
  grid.learning_rates = {0.01, 0.05};
  grid.epochs = {5, 20};
  grid.batch_size = 50;
  grid.max_tuples_per_action = 0;
  return grid;
}

TEST(TransitionTrainer, RecoversKnownLinearDynamics) {
  const TransitionDataset data = testing::linear_dataset(3000, 1);
  const TrainedBank trained = train_transition_bank(data, {small_grid(), 3, 0.2, 7});
  ASSERT_EQ(trained.networks.size(), 4u);
  for (const auto& n : trained.networks) {
    EXPECT_LT(n.test_mse, 2e-4) << trained.report["networks"][static_cast<std::size_t>(n.action * 2 + n.variable)].dump();
    EXPECT_GT(n.cv_mse, 0);
    EXPECT_NEAR(n.train_samples + n.test_samples, data.action_counts()[static_cast<std::size_t>(n.action)], 0);
  }
  EXPECT_EQ(trained.report["cv_results"].size(), 4u * 16u);
  // Predictions are in [v, B, m] layout and match the generating dynamics.
  const ScaledTransitions t = scaled_transitions(data);
  const torch::Tensor predicted = trained.bank.predict(t.states.narrow(0, 0, 100));
  ASSERT_EQ(predicted.sizes(), (std::vector<std::int64_t>{2, 100, 2}));
  for (std::int64_t i = 0; i < 100; ++i) {
    const int a = static_cast<int>(data.actions[static_cast<std::size_t>(i)]);
    EXPECT_NEAR(predicted[a][i][0].item<float>(), t.next_states[i][0].item<float>(), 0.05);
    EXPECT_NEAR(predicted[a][i][1].item<float>(), t.next_states[i][1].item<float>(), 0.05);
  }
}

// Every network takes the setting with the lowest mean CV MSE in the report's CV table (and
// reports that mean), and the choice is not the same setting everywhere by construction: the
// grid's first setting (1 epoch at the smallest rate) is the worst for every network here.
TEST(TransitionTrainer, ChoosesTheLowestMeanCvMseForEveryNetwork) {
  const TransitionDataset data = testing::linear_dataset(900, 4);
  GridSpec grid;
  grid.hidden_layers = {{6}};
  grid.activations = {Activation::Tanh, Activation::Relu};
  grid.learning_rates = {0.001, 0.03};
  grid.epochs = {1, 15};
  grid.batch_size = 50;
  grid.max_tuples_per_action = 0;
  const TrainedBank trained = train_transition_bank(data, {grid, 3, 0.2, 5});
  ASSERT_EQ(trained.networks.size(), 4u);
  const auto& table = trained.report["cv_results"];
  ASSERT_EQ(table.size(), 4u * 8u);
  int not_first = 0;
  for (const auto& n : trained.networks) {
    const std::string action = data.task.actions[static_cast<std::size_t>(n.action)];
    const std::string variable = data.task.state_variables[static_cast<std::size_t>(n.variable)].name;
    const nlohmann::json* best = nullptr;
    const nlohmann::json* first = nullptr;
    for (const auto& row : table) {
      if (row["action"] != action || row["variable"] != variable) continue;
      if (!first) first = &row;
      if (!best || row["cv_mse"].get<double>() < (*best)["cv_mse"].get<double>()) best = &row;
    }
    ASSERT_NE(best, nullptr);
    EXPECT_DOUBLE_EQ(n.cv_mse, (*best)["cv_mse"].get<double>()) << action << " " << variable;
    EXPECT_EQ(activation_name(n.chosen.activation), (*best)["activation"].get<std::string>()) << action << " " << variable;
    EXPECT_EQ(n.chosen.learning_rate, (*best)["learning_rate"].get<double>()) << action << " " << variable;
    EXPECT_EQ(n.chosen.epochs, (*best)["epochs"].get<int>()) << action << " " << variable;
    EXPECT_EQ(n.chosen.hidden, (*best)["hidden"].get<std::vector<int>>());
    not_first += best != first;
  }
  EXPECT_EQ(not_first, 4);
}

TEST(TransitionTrainer, SameSeedSameBank) {
  const TransitionDataset data = testing::linear_dataset(600, 2);
  GridSpec grid = small_grid();
  grid.hidden_layers = {{4}};
  grid.epochs = {2};
  const TrainedBank a = train_transition_bank(data, {grid, 2, 0.2, 3}), b = train_transition_bank(data, {grid, 2, 0.2, 3});
  ASSERT_EQ(a.bank.groups().size(), b.bank.groups().size());
  for (std::size_t g = 0; g < a.bank.groups().size(); ++g)
    EXPECT_TRUE(torch::equal(a.bank.groups()[g].networks.flat(), b.bank.groups()[g].networks.flat()));
}

// Training that diverges (here: an infinite target, which the dataset readers refuse but an
// in-memory dataset can hold, so every setting's loss is not finite)
// stops naming the network instead of choosing a setting or writing NaN weights.
TEST(TransitionTrainer, ADivergedNetworkStopsTheGridNamingIt) {
  TransitionDataset data = testing::linear_dataset(600, 2);
  for (std::size_t i = 0; i < data.size(); ++i)
    if (data.actions[i] == 1) data.next_states[i * 2 + 1] = std::numeric_limits<float>::infinity();  // q' of Push
  try {
    train_transition_bank(data, {small_grid(), 2, 0.2, 1});
    ADD_FAILURE() << "expected the grid to stop";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("network (Push, q): training diverged"), std::string::npos) << e.what();
  }
}

TEST(TransitionTrainer, RefusesActionsWithoutTuplesAndBadOptions) {
  TransitionDataset data = testing::linear_dataset(300, 2);
  for (auto& a : data.actions) a = 1;
  EXPECT_THROW(train_transition_bank(data, {small_grid(), 3, 0.2, 1}), InputError);
  data = testing::linear_dataset(300, 2);
  EXPECT_THROW(train_transition_bank(data, {small_grid(), 0, 0.2, 1}), InputError);  // a grid needs CV
}

TEST(Grid, ParsesKnownKeysAndNamesUnknownOnes) {
  const GridSpec grid = grid_from_json(nlohmann::json::parse(R"({"hidden_layers": [[3]], "epochs": [1, 4], "activations": ["relu"]})"), "g.json");
  EXPECT_EQ(grid.hidden_layers, (std::vector<std::vector<int>>{{3}}));
  EXPECT_EQ(grid.learning_rates.size(), 4u);  // default kept
  auto error = [](const std::string& text) {
    return testing::message_of<InputError>([&] { grid_from_json(nlohmann::json::parse(text), "g.json"); });
  };
  EXPECT_NE(error(R"({"learning_rate": [0.1]})").find("g.json: unknown key 'learning_rate'"), std::string::npos);
  EXPECT_NE(error(R"({"epochs": "ten"})").find("g.json: key 'epochs': an epoch count must be a list of integers, got \"ten\""), std::string::npos);
  EXPECT_NE(error(R"({"activations": "relu"})").find("g.json: key 'activations' has the wrong type"), std::string::npos);
  // Integers strictly: nlohmann's get<int> would truncate these or convert them with undefined
  // behaviour (tests/fuzz found the float).
  EXPECT_NE(error(R"({"hidden_layers": [[5e56]]})").find("key 'hidden_layers': a layer width must be an integer in"), std::string::npos);
  EXPECT_NE(error(R"({"batch_size": 4294967496})").find("the batch size must be an integer in"), std::string::npos);
  EXPECT_NE(error(R"({"epochs": [2.5]})").find("an epoch count must be an integer in"), std::string::npos);
  EXPECT_NE(error(R"({"activations": ["swish"]})").find("unknown activation 'swish'"), std::string::npos);
  EXPECT_NE(error(R"({"epochs": [5, 3]})").find("strictly ascending"), std::string::npos);
  EXPECT_NE(error(R"({"learning_rates": [-1]})").find("learning_rates: -1"), std::string::npos);
}

class BankFile : public ::testing::Test {
 protected:
  void SetUp() override {
    data_ = testing::linear_dataset(800, 5);
    GridSpec grid = small_grid();
    grid.hidden_layers = {{6}, {3, 3}};
    grid.epochs = {3};
    trained_ = train_transition_bank(data_, {grid, 2, 0.2, 1});
    save_bank(dir_.file("m.pt"), trained_.bank, trained_.report);
  }
  ScratchDir dir_;
  TransitionDataset data_;
  TrainedBank trained_;
};

TEST_F(BankFile, RoundTripsPredictionsAndReport) {
  const LoadedBank loaded = load_bank(dir_.file("m.pt"));
  EXPECT_EQ(loaded.bank.task(), data_.task);
  const torch::Tensor x = torch::rand({5000, 2});
  EXPECT_TRUE(torch::equal(loaded.bank.predict(x), trained_.bank.predict(x)));
  EXPECT_EQ(loaded.report["networks"].size(), 4u);
}

TEST_F(BankFile, RefusesBrokenFiles) {
  const std::string bytes = read_file(dir_.file("m.pt"));
  write_file_atomically(dir_.file("cut.pt"), bytes.substr(0, bytes.size() / 3), true);
  EXPECT_THROW(load_bank(dir_.file("cut.pt")), IoError);
  EXPECT_THROW(load_bank(dir_.file("missing.pt")), IoError);
  save_dataset(dir_.file("d.pt"), data_);
  EXPECT_THROW(load_bank(dir_.file("d.pt")), IoError);  // a dataset is not a models bundle
}

// A bundle whose meta.json was edited no longer matches its own TorchScript networks: refused.
TEST_F(BankFile, RefusesMetadataThatDoesNotDescribeItsNetworks) {
  auto edited = [&](const std::function<void(nlohmann::json&)>& edit) {
    torch::jit::ExtraFilesMap extra{{"meta.json", ""}, {"report.json", ""}};
    torch::jit::Module module = torch::jit::load(dir_.file("m.pt"), c10::nullopt, extra);
    nlohmann::json meta = nlohmann::json::parse(extra["meta.json"]);
    edit(meta);
    extra["meta.json"] = meta.dump();
    module.save(dir_.file("edited.pt"), extra);
    return testing::message_of<IoError>([&] { load_bank(dir_.file("edited.pt")); });
  };
  std::string e = edited([](nlohmann::json& meta) {
    auto& group = meta["groups"][0];
    group["activation"] = group["activation"] == "relu" ? "tanh" : "relu";
  });
  // meta.json's activation no longer matches the module's code: the code the exporter would
  // write for what meta.json says differs from the file's.
  EXPECT_NE(e.find("edited.pt: entry 'edited/code/__torch__.py' differs, not what GAME's exporter writes"), std::string::npos) << e;
  e = edited([](nlohmann::json& meta) {  // two networks' outputs swapped, between groups or within the only one
    auto& groups = meta["groups"];
    if (groups.size() >= 2)
      std::swap(groups[0]["outputs"][0], groups[1]["outputs"][0]);
    else
      std::swap(groups[0]["outputs"][0], groups[0]["outputs"][1]);
  });
  EXPECT_NE(e.find("edited.pt: meta.json's outputs of group 0 are not the networks' in the module"), std::string::npos) << e;
  // No hidden layer (the kernels need one: such a bundle segfaulted them), and networks bigger
  // than the file could hold (refused before any is allocated).
  e = edited([](nlohmann::json& meta) { meta["groups"][0]["hidden"] = nlohmann::json::array(); });
  EXPECT_NE(e.find("edited.pt: bad meta.json: a network needs at least one hidden layer, got hidden []"), std::string::npos) << e;
  e = edited([](nlohmann::json& meta) { meta["groups"][0]["hidden"] = {4096, 4096, 4096}; });
  EXPECT_NE(e.find("edited.pt: bad meta.json: its networks need more bytes of parameters than the file's"), std::string::npos) << e;
  EXPECT_NO_THROW(load_bank(dir_.file("m.pt")));
}

// Finite weights can still overflow: a bundle whose networks give non-finite predictions for
// states in its task's bounds (every weight 3e38) is refused at load, naming a network; it used
// to give a NaN fitness, which made MASTER keep an empty mapping.
TEST_F(BankFile, RefusesNetworksThatOverflowOnTheirTasksStates) {
  std::vector<BankGroup> groups = trained_.bank.groups();
  groups[0].networks.flat().fill_(3e38f);
  save_bank(dir_.file("huge.pt"), TransitionBank(trained_.bank.task(), groups), trained_.report);
  const std::string e = testing::message_of<IoError>([&] { load_bank(dir_.file("huge.pt")); });
  EXPECT_NE(e.find("huge.pt: network ("), std::string::npos) << e;
  EXPECT_NE(e.find(") predicts non-finite values for states in its task's bounds"), std::string::npos) << e;
}

// A bundle is data: one whose TorchScript forward() writes a file when run (the issue's
// exploit, through torch.from_file), carrying a genuine meta.json, report and parameters, is
// refused before any of its code runs, and the file is never made. So are an archive with an
// entry more, and a module with an attribute more (its pickled structure differs).
TEST_F(BankFile, RefusesABundleWhoseCodeIsNotTheExportersBeforeRunningIt) {
  const std::string planted = dir_.file("PWNED");
  torch::jit::ExtraFilesMap extra{{"meta.json", ""}, {"report.json", ""}};
  torch::jit::load(dir_.file("m.pt"), c10::nullopt, extra);  // the genuine metadata
  auto hostile = [&](const std::string& name, const std::string& forward, bool extra_attribute, bool extra_entry) {
    torch::jit::Module module("GameTransitionBank");
    module.register_attribute("training", c10::BoolType::get(), false);
    for (std::size_t g = 0; g < trained_.bank.groups().size(); ++g) {
      const auto& group = trained_.bank.groups()[g];
      for (int l = 0; l < group.networks.layers(); ++l) {
        module.register_parameter(fmt::format("g{}_w{}", g, l), group.networks.weight(l).contiguous().clone(), false);
        module.register_parameter(fmt::format("g{}_b{}", g, l), group.networks.bias(l).contiguous().clone(), false);
      }
      module.register_buffer(fmt::format("g{}_outputs", g),
                             torch::tensor(std::vector<std::int64_t>(group.outputs.begin(), group.outputs.end()), torch::kInt64));
    }
    if (extra_attribute) module.register_attribute("payload", c10::StringType::get(), std::string("x"));
    module.define(forward);
    torch::jit::ExtraFilesMap files = extra;
    if (extra_entry) files["evil.py"] = "print('hello')";
    module.save(dir_.file(name), files);
    return testing::message_of<IoError>([&] { load_bank(dir_.file(name)); });
  };
  // (its result used, or TorchScript's optimiser drops the call)
  const std::string writes_a_file = "def forward(self, states: Tensor) -> Tensor:\n"
                                    "    planted = torch.from_file('" + planted + "', True, 4)\n"
                                    "    return torch.zeros([2, states.size(0), 2]) + 0 * planted.sum()\n";
  std::string e = hostile("from_file.pt", writes_a_file, false, false);
  EXPECT_NE(e.find("from_file.pt: entry 'from_file/code/__torch__.py'"), std::string::npos) << e;
  EXPECT_NE(e.find("refused before any of it is loaded"), std::string::npos) << e;
  EXPECT_FALSE(std::filesystem::exists(planted)) << "the bundle's code ran";
  const std::string harmless = "def forward(self, states: Tensor) -> Tensor:\n    return torch.zeros([2, states.size(0), 2])\n";
  e = hostile("entry.pt", harmless, false, true);
  EXPECT_NE(e.find("entry.pt: 27 archive entries where the exporter writes 26"), std::string::npos) << e;
  e = hostile("attribute.pt", harmless, true, false);
  EXPECT_NE(e.find("attribute.pt: entry 'attribute/"), std::string::npos) << e;
  EXPECT_FALSE(std::filesystem::exists(planted));
  EXPECT_NO_THROW(load_bank(dir_.file("m.pt")));
}

// Python (Debian's python3-torch) loads both files with plain torch and agrees with C++.
TEST_F(BankFile, PythonTorchLoadsModelsAndDataset) {
  if (testing::run_program("/usr/bin/python3", "-c 'import torch'") != 0)
    GTEST_SKIP() << "/usr/bin/python3 has no torch module (apt-get install python3-torch): cannot check Python interop";
  save_dataset(dir_.file("d.pt"), data_);
  const torch::Tensor inputs = torch::rand({9000, 2});  // more than one chunk
  c10::impl::GenericDict expected(c10::StringType::get(), c10::AnyType::get());
  expected.insert("inputs", inputs);
  expected.insert("predictions", trained_.bank.predict(inputs));
  const auto n = static_cast<std::int64_t>(data_.size());
  expected.insert("states", torch::from_blob(data_.states.data(), {n, 2}, torch::kFloat32).clone());
  expected.insert("next_states", torch::from_blob(data_.next_states.data(), {n, 2}, torch::kFloat32).clone());
  expected.insert("actions", torch::from_blob(data_.actions.data(), {n}, torch::kInt64).clone());
  expected.insert("rewards", torch::from_blob(data_.rewards.data(), {n}, torch::kFloat32).clone());
  expected.insert("terminated", torch::from_blob(data_.terminated.data(), {n}, torch::kUInt8).to(torch::kBool));
  const auto bytes = torch::pickle_save(c10::IValue(expected));
  write_file_atomically(dir_.file("expected.pt"), std::string(bytes.begin(), bytes.end()), true);
  const std::vector<std::string> command = {"/usr/bin/python3", GAME_SOURCE_DIR "/tests/python/check_interop.py", dir_.file("m.pt"), dir_.file("d.pt"),
                                            dir_.file("expected.pt")};
  ChildOptions shown;  // its output in the test's log
  EXPECT_EQ(run_child(command, shown).status, 0) << command[1];
}

}  // namespace
}  // namespace game
