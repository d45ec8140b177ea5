// A third task family from outside the library (tests/relay_family.cpp, registered by one
// call) runs through the command line with no edit anywhere else: env info, agent train with
// per-runner and shared weights, data collect by training, by a saved agent and at random, models
// train, evolve on the networks, and agent eval of the trained runners. The conformance suite
// (conformance_test.cpp, linked with the same family) checks its dynamics and seams.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_in_process.h"
#include "data/dataset_file.h"
#include "envs/registry.h"
#include "rl/agent_file.h"
#include "test_support.h"
#include "util/atomic_file.h"
#include "util/json_text.h"

namespace game {
namespace {

using game::testing::expect_error;
using game::testing::game;

nlohmann::json json_of(const game::testing::Ran& r) {
  EXPECT_EQ(r.status, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

TEST(ThirdFamily, IsKnownByNameAndDescribedByEnvInfo) {
  EXPECT_EQ(std::string(task_family("relay-3").kind()), "smdp");
  const nlohmann::json info = json_of(game("env info --env relay-3"));
  EXPECT_EQ(info.dump().find("open_2") != std::string::npos, true) << info.dump();
  expect_error("env info --env relay-9", "unknown environment 'relay-9'");
}

TEST(ThirdFamily, TrainsCollectsFitsModelsAndSearchesThroughTheCommandLine) {
  game::testing::ScratchDir dir;
  const std::string agent = dir.file("relay2.agent"), shared = dir.file("shared.agent"), source = dir.file("d_source.pt"),
                    target = dir.file("d_target.pt"), models = dir.file("models.pt"), grid = dir.file("grid.json");

  // agent train: the generic SMDP learner, one weight set per runner (or one shared).
  const nlohmann::json trained = json_of(game("--seed 2 agent train --env relay-2 --hours 0.2 --out " + agent));
  EXPECT_EQ(trained.at("weights"), "independent");
  EXPECT_GT(trained.at("episodes").get<long>(), 10);
  EXPECT_EQ(load_agent(agent).others.size(), 1u);  // two runners, two sets
  EXPECT_EQ(json_of(game("--seed 2 agent train --env relay-2 --hours 0.05 --shared-weights --out " + shared)).at("weights"), "shared");
  EXPECT_TRUE(load_agent(shared).others.empty());

  // data collect: D_source by learning runners, D_target at random, and by a saved agent.
  const nlohmann::json s = json_of(game("--seed 3 data collect --env relay-2 --train --hours 0.1 --out " + source));
  EXPECT_GT(s.at("tuples").get<long>(), 100);
  json_of(game("--seed 4 data collect --env relay-3 --random --episodes 60 --out " + target));
  EXPECT_EQ(load_dataset(target).task.name, "relay-3");
  EXPECT_GT(json_of(game("--seed 4 data collect --agent " + agent + " --episodes 5 --out " + dir.file("by_agent.pt"))).at("tuples").get<long>(), 0);

  // models train and evolve: the networks of relay-3, searched for relay-3 -> relay-2 mappings.
  write_file_atomically(grid, std::string(R"({"hidden_layers": [[4]], "activations": ["tanh"], "learning_rates": [0.01], "epochs": [2], "refit_restarts": 1})"));
  ASSERT_EQ(game("models train --data " + target + " --out " + models + " --grid " + grid + " --folds 0").status, 0);
  const game::testing::Ran evolved = game("--seed 5 evolve --models " + models + " --source " + source + " --fes 30 --trials 2 --out " +
                                          dir.file("search.json"));
  ASSERT_EQ(evolved.status, 0) << evolved.err;
  const nlohmann::json search = read_json_file(dir.file("search.json"));
  EXPECT_EQ(search.dump().find("Pass2") != std::string::npos, true) << "the best mappings are named in relay-3's actions";

  // agent eval of the trained runners.
  EXPECT_EQ(game("agent eval --agent " + agent + " --episodes 5").status, 0);
}

}  // namespace
}  // namespace game
