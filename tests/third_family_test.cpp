// A third task family from outside the library (tests/relay_family.cpp, registered by one
// call) runs through the command line with no edit anywhere else: env info, agent train with
// per-runner and shared weights, data collect by training, by a saved agent and at random, models
// train, evolve on the networks, agent eval of the trained runners, env rollout and agent
// transfer. The conformance suite
// (conformance_test.cpp, linked with the same family) checks its dynamics and seams.

#include <filesystem>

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

TEST(ThirdFamily, RollsOutAndTransfersThroughTheCommandLine) {
  game::testing::ScratchDir dir;
  const std::string agent = dir.file("relay2.agent"), transferred = dir.file("relay3.agent");
  // env rollout: the family's one fixed policy (the default every family has), then the agent's
  // runners; the family writes no traces.
  nlohmann::json random = json_of(game("--seed 2 env rollout --env relay-3 --episodes 7"));
  EXPECT_EQ(random.at("policy"), "random");
  EXPECT_EQ(random.at("episodes"), 7);
  EXPECT_GT(random.at("mean_decisions").get<double>(), 0.0);
  EXPECT_EQ(random.count("ends"), 0u);
  nlohmann::json again = json_of(game("--seed 2 env rollout --env relay-3 --episodes 7"));
  for (nlohmann::json* j : {&random, &again}) j->erase("wall_seconds"), j->erase("sim_seconds_per_wall_second");
  EXPECT_EQ(again, random);  // the seed decides the episodes
  expect_error("env rollout --env relay-3 --policy hold", "unknown policy 'hold' for relay-3 (known: random)");
  expect_error("env rollout --env relay-3 --trace " + dir.file("t.jsonl"), "--trace: relay-3 writes no traces");
  EXPECT_FALSE(std::filesystem::exists(dir.file("t.jsonl")));

  // agent transfer by the family's default method (CMAC weights) through its hand-coded
  // mapping, then learning on from the transferred weights and a rollout of them.
  json_of(game("--seed 2 agent train --env relay-2 --hours 0.1 --out " + agent));
  const nlohmann::json t = json_of(game("agent transfer --source " + agent + " --target-env relay-3 --mapping handcoded --out " + transferred));
  EXPECT_EQ(t.at("method"), "cmac weights");
  EXPECT_EQ(t.at("weight_sets"), 3);
  EXPECT_EQ(t.at("cmac_transfer"), "jmlr2007");
  EXPECT_EQ(load_agent(transferred).info.task.name, "relay-3");
  EXPECT_EQ(game("agent train --env relay-3 --hours 0.02 --init " + transferred + " --out " + dir.file("trained.agent")).status, 0);
  EXPECT_EQ(json_of(game("env rollout --env relay-3 --agent " + transferred + " --episodes 3")).at("policy"), "learned");
  // The random-weights control takes no mapping; a prior cannot go into an agent file.
  EXPECT_EQ(json_of(game("agent transfer --source " + agent + " --target-env relay-3 --method 'random weights' --out " + dir.file("r.agent")))
                .at("method"),
            "random weights");
  expect_error("agent transfer --source " + agent + " --target-env relay-3 --method 'random weights' --mapping handcoded --out " + dir.file("x"),
               "takes no mapping");
  expect_error("agent transfer --source " + agent + " --target-env relay-3 --method 'q-value reuse' --mapping handcoded --out " + dir.file("x"),
               "from a prior");
  expect_error("agent transfer --source " + agent + " --target-env relay-3 --out " + dir.file("x"), "give --mapping");
  expect_error("agent transfer --source " + agent + " --target-env mc2d --mapping handcoded --out " + dir.file("x"), "of another task family");
  EXPECT_FALSE(std::filesystem::exists(dir.file("x")));
}

}  // namespace
}  // namespace game
