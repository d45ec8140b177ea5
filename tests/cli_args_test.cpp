// The `game` command line in-process, through run_cli(): argument errors, refusals and help,
// without starting a process (and LibTorch) per case. Exit status 2 and exactly one line
// "game: error: ..." on stderr for every failure, as main() gives them.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "cli_in_process.h"
#include "test_support.h"
#include "util/atomic_file.h"

namespace {

using game::testing::expect_error;
using game::testing::game;
using game::testing::Ran;
using game::testing::ScratchDir;

TEST(RunCli, HelpExitsZeroOnEveryCommand) {
  for (const char* command :
       {"--help", "env --help", "env info --help", "env rollout --help", "agent train --help", "agent eval --help", "data collect --help",
        "models train --help", "evolve --help", "experiment mountain-car --help", "stats ranksum --help"}) {
    const Ran r = game(command);
    EXPECT_EQ(r.status, 0) << command;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << command;
  }
}

TEST(RunCli, MountainCarBadInputGivesOneLineAndExitTwo) {
  ScratchDir dir;
  expect_error("env info --env mc4d", "unknown environment 'mc4d'");
  expect_error("env rollout --env mc2d --actions 0,3", "action 3 out of range");
  expect_error("env rollout --env mc2d --actions Up", "'Up'");
  expect_error("env rollout --env mc2d --start=-1.5,0", "start x = -1.5 is outside");
  expect_error("env rollout --env mc2d --start=-0.5", "needs 2 values");
  expect_error("env rollout --env mc2d --policy greedy", "unknown policy 'greedy'");
  expect_error("agent train --env mc2d --episodes 1 --tiles 8,8,8", "--tiles");
  expect_error("agent train --env mc2d --alpha 0", "alpha");
  expect_error("agent train --env mc2d --frobnicate", "frobnicate");
  expect_error("env", "subcommand");
  expect_error("--threads x env info --env mc2d", "--threads");
  expect_error("agent eval --agent " + dir.file("missing.bin"), "missing.bin: cannot open");

  const std::string agent = dir.file("agent.bin");
  ASSERT_EQ(game("agent train --env mc2d --episodes 2 --out " + agent).status, 0);
  std::string bytes = game::read_file(agent);
  game::write_file_atomically(agent, bytes.substr(0, bytes.size() / 2), true);
  expect_error("agent eval --agent " + agent, "agent.bin: corrupt or truncated");

  // A failed training leaves no output.
  const std::string none = dir.file("none.bin");
  expect_error("agent train --env mc2d --episodes 2 --lambda 3 --out " + none, "lambda");
  EXPECT_FALSE(std::filesystem::exists(none));
}

TEST(RunCli, KeepawayBadInputGivesOneLineAndExitTwo) {
  ScratchDir dir;
  expect_error("env info --env keepaway-3v3", "takers < keepers");
  expect_error("env info --env keepaway-9v2", "keepers <= 7");
  expect_error("env rollout --env keepaway-3v2-5x5", "field size must be in [10, 60] m, got 5");
  expect_error("env rollout --env keepaway-3v2 --policy greedy", "unknown keeper policy 'greedy'");
  expect_error("env rollout --env keepaway-3v2 --steps 4", "--steps is for MDP tasks");
  expect_error("env rollout --env mc2d --trace " + dir.file("t.jsonl"), "--trace is for SMDP tasks");
  expect_error("agent train --env keepaway-3v2 --hours 0", "--hours must be a number of simulated hours in (0, 100000], got 0");
  expect_error("agent train --env mc2d --hours 1", "--hours counts simulated time");
  expect_error("data collect --env keepaway-3v2 --random --max-steps 10 --out " + dir.file("d.pt"), "--max-steps is for MDP tasks");
  expect_error("data collect --env keepaway-3v2 --random --transition step --out " + dir.file("d.pt"), "'decision' or 'cycle'");
  expect_error("data collect --env mc2d --random --hours 1 --out " + dir.file("d.pt"), "--hours and --shared-weights are for SMDP tasks");
  const std::string garbage = dir.file("garbage.bin");
  game::write_file_atomically(garbage, std::string("not an agent"), true);
  expect_error("env rollout --env keepaway-3v2 --agent " + garbage, "not a GAME agent file");
  const std::string agent = dir.file("keepers.bin");
  ASSERT_EQ(game("agent train --env keepaway-3v2 --hours 0.01 --out " + agent).status, 0);
  expect_error("env rollout --env keepaway-4v3 --agent " + agent, "trained on keepaway-3v2, not keepaway-4v3");
  expect_error("agent transfer --source " + agent + " --target-env keepaway-4v3 --mapping '0,1|0' --out " + dir.file("x.bin"), "mapping");
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.bin")));
}

// Small data and networks made in-process (a fraction of a second without a process per step),
// then every refusal of the data, models, fitness and search commands.
TEST(RunCli, DataModelsAndSearchBadInput) {
  ScratchDir dir;
  const std::string d3 = dir.file("d3.pt"), d2 = dir.file("d2.pt"), m = dir.file("m.pt"), grid = dir.file("grid.json");
  ASSERT_EQ(game("data collect --env mc3d --episodes 2 --random --max-steps 1000 --seed 1 --out " + d3).status, 0);
  ASSERT_EQ(game("data collect --env mc2d --episodes 3 --train --seed 1 --out " + d2).status, 0);
  game::write_file_atomically(
      grid, std::string(R"({"hidden_layers": [[6]], "activations": ["relu"], "learning_rates": [0.01], "epochs": [2], "refit_restarts": 1})"));
  ASSERT_EQ(game("models train --data " + d3 + " --out " + m + " --grid " + grid + " --folds 0").status, 0);

  // Data and models: mismatched task, unknown grid key, missing files, an action without tuples.
  expect_error("data collect --env mc3d --episodes 1 --out " + dir.file("x.pt"), "exactly one of --random, --train, --agent");
  expect_error("models eval --models " + m + " --data " + d2, "the dataset's task does not match the models' in " + m + " (task 'mc2d' vs 'mc3d'");
  game::write_file_atomically(grid, std::string(R"({"hidden": [[6]]})"));
  expect_error("models train --data " + d3 + " --out " + dir.file("m2.pt") + " --grid " + grid, "unknown key 'hidden'");
  EXPECT_FALSE(std::filesystem::exists(dir.file("m2.pt")));
  expect_error("models info " + dir.file("nothing.pt"), "nothing.pt: cannot open");
  expect_error("models train --data " + dir.file("nothing.pt") + " --out " + dir.file("m3.pt"), "nothing.pt");
  const std::string one = dir.file("one.pt");
  ASSERT_EQ(game("data collect --env mc2d --episodes 1 --random --max-steps 3 --out " + one).status, 0);
  expect_error("models train --data " + one + " --out " + dir.file("m4.pt"), "too few");

  // Fitness and search.
  const std::string models = " --models " + m + " --source " + d2;
  expect_error("fitness" + models + " --mapping 0,1,0|1,0,2,0,2", "3 state genes given");
  expect_error("fitness" + models + " --mapping 0,1,0,5|1,0,2,0,2", "state gene 3 = 5 is out of range 0..1");
  expect_error("fitness --models " + m + " --source " + d3 + " --mapping 0,1,0,1|1,0,2,0,2", "both for 'mc3d'");
  expect_error("evolve --algo anneal" + models, "unknown algorithm 'anneal'");
  expect_error("evolve --algo game --pop 1" + models, "population must be >= 2");
  expect_error("evolve --algo master --master-limit 100" + models, "exceeds the limit");
  expect_error("stats ranksum --a 1,2,x --b 3,4", "'x' is not a finite number");
}

// Every numeric flag reads plain decimals (CLI11 alone reads them with strtoll/strtold, base 0:
// "0x10" was 16, "010" 8, and "nan" or "inf" a threshold), and a count is not negative.
TEST(RunCli, NumbersOnEveryFlagAreFiniteDecimalsNamedWhenNot) {
  expect_error("agent train --env mc2d --episodes 1 --threshold nan", "--threshold: 'nan' is not a finite decimal number");
  expect_error("agent train --env mc2d --episodes 1 --threshold inf", "--threshold: 'inf' is not a finite decimal number");
  expect_error("agent train --env mc2d --episodes 1 --threshold 1e999", "--threshold: '1e999' is not a finite decimal number");
  expect_error("agent train --env mc2d --episodes 1 --alpha 0x1p-3", "--alpha: '0x1p-3' is not a finite decimal number");
  expect_error("env rollout --env mc2d --steps -1", "--steps must be >= 0, got -1");
  expect_error("env rollout --env mc2d --steps 0x10", "--steps: '0x10' is not a decimal integer");
  expect_error("env rollout --env mc2d --max-steps 1e3", "--max-steps: '1e3' is not a decimal integer");
  expect_error("env rollout --env mc2d --max-steps +5", "--max-steps: '+5' is not a decimal integer");
  expect_error("--threads 0x2 env info --env mc2d", "--threads: '0x2' is not a decimal integer");
  expect_error("evolve --fes 0b101 --models m.pt --source d.pt", "--fes: '0b101' is not a decimal integer");
  expect_error("evolve --islands -1 --models m.pt --source d.pt", "--islands must be >= 0 (0: one population per trial), got -1");
  expect_error("stats ranksum --a 0x10,2 --b 3,4", "--a: '0x10' is not a finite number");
  expect_error("agent train --env mc2d --episodes 1 --tiles 0x8", "--tiles: '0x8' is not an integer");
  // Leading zeros are decimal (not octal), and a decimal real with an exponent is a number.
  const Ran ten = game("env rollout --env mc2d --seed 1 --policy random --steps 010");
  ASSERT_EQ(ten.status, 0) << ten.err;
  EXPECT_EQ(std::count(ten.out.begin(), ten.out.end(), '\n'), 12);  // the header, the start and 10 steps
  EXPECT_EQ(game("agent train --env mc2d --episodes 1 --threshold 2.5e2 --alpha .5").status, 0);
}

TEST(RunCli, ExperimentRefusesConfigErrors) {
  ScratchDir dir;
  game::write_file_atomically(dir.file("typo.json"), std::string(R"({"transfer_trails": 3})"));
  expect_error("experiment mountain-car --config " + dir.file("typo.json") + " --out " + dir.file("other"), "transfer_trails");
  game::write_file_atomically(dir.file("type.json"), std::string(R"({"transfer_trials": "three"})"));
  expect_error("experiment mountain-car --config " + dir.file("type.json") + " --out " + dir.file("other"), "transfer_trials");
  EXPECT_FALSE(std::filesystem::exists(dir.file("other") + "/summary.json"));
}

}  // namespace
