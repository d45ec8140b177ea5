// The experiment runner end to end on a tiny config: a complete report, refusals, and resume
// after a kill giving the same results as an uninterrupted run.

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <algorithm>
#include <cstdio>
#include <map>
#include <vector>
#include <thread>

#include <nlohmann/json.hpp>

#include "test_support.h"
#include "util/atomic_file.h"

namespace {

namespace fs = std::filesystem;
using game::testing::ScratchDir;

const char* kTinyConfig = R"({"source_episodes": 20, "target_exploration_episodes": 3, "folds": 2,
  "grid": {"hidden_layers": [[8]], "activations": ["relu"], "learning_rates": [0.01], "epochs": [3], "refit_restarts": 1},
  "search_trials": 2, "transfer_trials": 4, "curve_episodes": 20, "max_episodes": 80,
  "tuning": {"alpha": [0.2, 0.75], "lambda": [0.9], "seeds": 1, "episodes": 10}})";

int run(const std::string& args) {
  const int status = std::system((std::string(GAME_BINARY) + " " + args + " >/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Every trial file and the summary, as text (none of them holds a wall time).
std::map<std::string, std::string> results_of(const fs::path& out) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(out / "transfer"))
    if (entry.is_regular_file()) files[fs::relative(entry.path(), out).string()] = game::read_file(entry.path().string());
  files["summary.json"] = game::read_file((out / "summary.json").string());
  return files;
}

TEST(Experiment, TinyRunProducesACompleteReport) {
  ScratchDir dir;
  game::write_file_atomically(dir.file("tiny.json"), std::string(kTinyConfig));
  const std::string out = dir.file("mc");
  ASSERT_EQ(run("experiment mountain-car --config " + dir.file("tiny.json") + " --out " + out), 0);
  for (const char* file : {"report.md", "figure1.png", "figure3.png", "summary.json", "models.pt", "d_source.pt", "d_target.pt",
                           "search/game.json", "search/rmhc.json", "search/master.json"})
    EXPECT_TRUE(fs::exists(fs::path(out) / file)) << file;
  const auto summary = nlohmann::json::parse(game::read_file(out + "/summary.json"));
  EXPECT_EQ(summary["table1"].size(), 3u);
  EXPECT_GE(summary["transfer"].size(), 3u);  // no transfer, hand-coded, at least one found mapping
  EXPECT_EQ(summary["hypotheses"].size(), 5u);
  // MASTER's blend is an agent of its own, every agent went through the tuning grid, and
  // MASTER's score as the paper reports it stands beside its mapping's fitness.
  bool blend = false;
  for (const auto& agent : summary["transfer"]) {
    blend |= agent["agent"] == "master-blend" && agent["method"] == "master blend";
    EXPECT_EQ(agent["tuning"].size(), 2u) << agent["agent"];
    EXPECT_TRUE(fs::exists(fs::path(out) / "tuning" / (agent["agent"].get<std::string>() + ".json"))) << agent["agent"];
    if (agent["agent"] == "no-transfer") EXPECT_EQ(agent["sarsa"]["alpha"], 0.75);  // kept, whatever the grid says
  }
  EXPECT_TRUE(blend);
  EXPECT_TRUE(summary["table1"][2].contains("master_score"));
  const std::string report = game::read_file(out + "/report.md");
  for (const char* section : {"## Table I", "score as the paper reports it", "## Target agents' settings", "### Tuning grids",
                              "## Time to threshold", "keep falling", "## Rank-sum tests", "## Hypotheses", "figure3.png"})
    EXPECT_NE(report.find(section), std::string::npos) << section;

  // Refusals: the same folder without --resume; another config in it; a config typo.
  EXPECT_EQ(run("experiment mountain-car --config " + dir.file("tiny.json") + " --out " + out), 2);
  EXPECT_EQ(run("experiment mountain-car --out " + out), 2);
  game::write_file_atomically(dir.file("typo.json"), std::string(R"({"transfer_trails": 3})"));
  EXPECT_EQ(run("experiment mountain-car --config " + dir.file("typo.json") + " --out " + dir.file("other")), 2);
  game::write_file_atomically(dir.file("type.json"), std::string(R"({"transfer_trials": "three"})"));
  EXPECT_EQ(run("experiment mountain-car --config " + dir.file("type.json") + " --out " + dir.file("other")), 2);
}

TEST(Experiment, ResumeAfterAKillGivesTheSameResults) {
  ScratchDir dir;
  game::write_file_atomically(dir.file("tiny.json"), std::string(kTinyConfig));
  const std::string config = " --config " + dir.file("tiny.json");
  ASSERT_EQ(run("experiment mountain-car" + config + " --out " + dir.file("whole")), 0);

  // Start again elsewhere and kill it once some transfer trials are written.
  const fs::path cut = dir.file("cut");
  const pid_t child = fork();
  if (child == 0) {
    // exec: the shell becomes the game process, so the child's pid is the one to kill.
    execl("/bin/sh", "sh", "-c", ("exec " + std::string(GAME_BINARY) + " experiment mountain-car" + config + " --out " + cut.string() + " >/dev/null 2>&1").c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  bool killed = false;
  for (int i = 0; i < 600 && !killed; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    int trials = 0;
    if (fs::exists(cut / "transfer"))
      for (const auto& entry : fs::recursive_directory_iterator(cut / "transfer")) trials += entry.is_regular_file();
    if (trials >= 2) {
      kill(child, SIGKILL);
      killed = true;
    }
  }
  int status = 0;
  waitpid(child, &status, 0);
  if (fs::exists(cut / "summary.json")) {
    // The run outpaced the poll and finished: lose the last half of its trials and the summary
    // instead, as a kill between trials would (every file is written atomically).
    std::vector<fs::path> trials;
    for (const auto& entry : fs::recursive_directory_iterator(cut / "transfer"))
      if (entry.is_regular_file()) trials.push_back(entry.path());
    std::sort(trials.begin(), trials.end());
    for (std::size_t i = trials.size() / 2; i < trials.size(); ++i) fs::remove(trials[i]);
    fs::remove(cut / "summary.json");
    std::printf("note: the run finished before the kill; resuming from a folder with half its trials removed\n");
  }
  ASSERT_EQ(run("experiment mountain-car" + config + " --out " + cut.string() + " --resume"), 0);
  EXPECT_EQ(results_of(cut), results_of(dir.file("whole")));
}

}  // namespace
