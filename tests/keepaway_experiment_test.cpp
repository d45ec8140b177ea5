// `game experiment keepaway` end to end on a tiny config (minutes of simulated time, not
// hours): every stage runs, the report has Table II, Figures 2 and 4 and all five hypotheses,
// Table II is recomputed from the search files, a run killed in the transfer stage and resumed
// gives the same files, and MASTER is refused with its count before any work.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "run_and_kill.h"
#include "child_support.h"
#include "test_support.h"
#include "util/atomic_file.h"

namespace {

namespace fs = std::filesystem;
using game::testing::finished_files;
using game::testing::run_and_kill;
using game::testing::ScratchDir;

const char* kTinyConfig = R"({"source_hours": 0.1, "target_episodes": 40, "folds": 2,
 "grid": {"hidden_layers": [[6]], "activations": ["tanh"], "learning_rates": [0.01], "epochs": [3], "refit_restarts": 1},
 "search_trials": 2, "search_fes": 60,
 "searchers": {"game": {"population": 10, "crossover_rate": 0.8, "mutation_rate": 0.04, "crossover": "fusion", "tournament": 3, "elite": 1},
               "rmhc": {}},
 "transfer_trials": 3, "threshold_seconds": 4.8, "threshold_window": 20, "max_hours": 0.2, "curve_step_hours": 0.05})";

nlohmann::json json_of(const fs::path& file) { return nlohmann::json::parse(game::read_file(file.string())); }

int run(const std::string& args, std::string* output = nullptr) {
  const std::string log = fs::temp_directory_path() / ("keepaway_experiment_test." + std::to_string(::getpid()) + ".log");
  const int status = game::testing::run_program(GAME_BINARY, args, log);
  if (output) *output = game::read_file(log);
  fs::remove(log);
  return status;
}

// Every result file but the figures, the report and the wall times: timings.json, the
// searches' seconds, and the models' (models.pt holds its report, seconds included; its
// networks show in the searches).
std::map<std::string, std::string> results_of(const fs::path& out) {
  std::map<std::string, std::string> files;
  for (const auto& [name, stamp] : finished_files(out)) {
    if (fs::path(name).extension() == ".png" || name == "report.md" || name == "timings.json" || name.rfind("models.", 0) == 0) continue;
    if (name.rfind("search/", 0) == 0) {
      auto search = nlohmann::json::parse(stamp.content);
      for (auto& t : search["trials"]) t.erase("seconds");
      files[name] = search.dump();
    } else {
      files[name] = stamp.content;
    }
  }
  return files;
}

class KeepawayExperiment : public ::testing::Test {
 protected:
  void SetUp() override {
    config_ = dir_.file("tiny.json");
    game::write_file_atomically(config_.string(), std::string(kTinyConfig));
  }
  std::string command(const fs::path& out, const std::string& extra = "") const {
    return "experiment keepaway --threads 2 --config " + config_.string() + " --out " + out.string() + extra;
  }
  ScratchDir dir_;
  fs::path config_;
};

TEST_F(KeepawayExperiment, TinyRunHasEveryStageTableTwoBothFiguresAndAllHypothesesAndResumesAfterAKill) {
  const fs::path out = dir_.file("ka");
  ASSERT_EQ(run(command(out)), 0);
  for (const char* file : {"d_source.pt", "d_target.pt", "source.agent", "models.pt", "search/game.json", "search/rmhc.json", "summary.json",
                           "report.md", "figure2.png", "figure4.png"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
  const nlohmann::json summary = json_of(out / "summary.json");
  // The paper's pair (3v2 -> 4v3) stands beside the paper's figures; another pair's summary
  // holds none (null), as its report shows.
  EXPECT_EQ(summary["paper_hand_coded_fitness"], 0.99427);
  // Table II from the search files: best fitness range and mean FEs to the best.
  for (const auto& row : summary["table2"]) {
    EXPECT_EQ(row["paper"].is_object(), row["algorithm"] == "game" || row["algorithm"] == "rmhc") << row["algorithm"];
    const nlohmann::json search = json_of(out / "search" / (row["algorithm"].get<std::string>() + ".json"));
    double lo = 2, hi = -1, fes = 0;
    for (const auto& t : search["trials"]) {
      lo = std::min(lo, t["fitness"].get<double>());
      hi = std::max(hi, t["fitness"].get<double>());
      fes += t["fes_to_best"].get<double>() / static_cast<double>(search["trials"].size());
      EXPECT_EQ(t["fes"], 60);
    }
    EXPECT_DOUBLE_EQ(row["best_fitness_min"].get<double>(), lo);
    EXPECT_DOUBLE_EQ(row["best_fitness_max"].get<double>(), hi);
    EXPECT_DOUBLE_EQ(row["mean_fes_to_best"].get<double>(), fes);
  }
  // The agents: no transfer, the hand-coded mapping, the searchers' mappings, the control.
  std::set<std::string> methods;
  for (const auto& row : summary["transfer"]) {
    methods.insert(row["method"].get<std::string>());
    EXPECT_EQ(row["trials"], 3);
    EXPECT_GE(row["mean_hours"].get<double>(), 0.0);
  }
  EXPECT_EQ(methods, (std::set<std::string>{"none", "cmac weights", "random weights"}));
  // Beside each searcher's agent on its best mapping, one over its trials' mappings: transfer
  // trial k through search trial k mod 2's best, its fitness their mean.
  for (const std::string searcher : {"game", "rmhc"}) {
    const nlohmann::json search = json_of(out / "search" / (searcher + ".json"));
    const auto row = std::find_if(summary["transfer"].begin(), summary["transfer"].end(), [&](const auto& r) { return r["agent"] == searcher + "-trials"; });
    ASSERT_NE(row, summary["transfer"].end()) << searcher;
    ASSERT_EQ((*row)["trial_genes"].size(), 2u);
    double mean = 0;
    for (int t = 0; t < 2; ++t) {
      const auto& trial = search["trials"][t];
      const std::string genes = fmt::format("{}|{}", fmt::join(trial["state"].get<std::vector<int>>(), ","), fmt::join(trial["action"].get<std::vector<int>>(), ","));
      EXPECT_EQ((*row)["trial_genes"][t], genes);
      mean += trial["fitness"].get<double>() / 2;
    }
    EXPECT_NEAR((*row)["offline_fitness"].get<double>(), mean, 1e-12);
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(json_of(out / "transfer" / (searcher + "-trials") / ("trial-00" + std::to_string(k) + ".json"))["trial_mapping"], (*row)["trial_genes"][k % 2]);
  }
  EXPECT_EQ(summary["transfer"].back()["agent"], "random-weights");
  EXPECT_EQ(summary["transfer"][1]["agent"], "hand-coded");
  EXPECT_EQ(summary["transfer"][1]["genes"], "0,1,2,2,3,4,4,5,6,6,7,8,8,9,10,10,11,12,12|0,1,2,2");
  std::set<std::string> ids;
  for (const auto& h : summary["hypotheses"]) ids.insert(h["id"].get<std::string>());
  EXPECT_EQ(ids, (std::set<std::string>{"H1", "H2", "H3", "H4", "H5", "H3 (trials)", "H4 (trials)"}));
  const std::string report = game::read_file((out / "report.md").string());
  for (const char* part :
       {"## Table II", "## The target's transition networks", "figure2.png", "figure4.png", "**H1**", "**H5**", "cut by **cycle**",
        // per-keeper agents and rho_CMAC by default; the one departure, the exact state; each
        // network's chosen setting
        "## Departures from the paper (by this run's config)\n\n- players act on the exact state (`keepaway-3v2-full`, `keepaway-4v3-full`)",
        "per-keeper weights", "| Hold | dist(K1,C) | (6) | tanh | 0.01 | 3 |"})
    EXPECT_NE(report.find(part), std::string::npos) << part;

  // Killed once a transfer trial is written, then resumed: the same files.
  const fs::path cut = dir_.file("cut");
  auto trials_in = [&] {
    int n = 0;
    if (fs::exists(cut / "transfer"))
      for (const auto& e : fs::recursive_directory_iterator(cut / "transfer")) n += e.is_regular_file() && e.path().extension() == ".json";
    return n;
  };
  run_and_kill(
      command(cut), cut, [&] { return trials_in() >= 1; }, "transfer");
  ASSERT_EQ(run(command(cut, " --resume")), 0);
  const auto resumed = results_of(cut), whole = results_of(out);
  ASSERT_EQ(resumed.size(), whole.size());
  for (const auto& [name, content] : whole) {
    ASSERT_TRUE(resumed.count(name)) << name;
    EXPECT_TRUE(resumed.at(name) == content) << name << " differs after the kill and resume";
  }
}

TEST_F(KeepawayExperiment, MasterIsRefusedWithItsCountBeforeAnyWork) {
  const fs::path config = dir_.file("master.json");
  game::write_file_atomically(config.string(), std::string(R"({"searchers": {"game": {}, "rmhc": {}, "master": {}}})"));
  const fs::path out = dir_.file("master");
  std::string output;
  EXPECT_EQ(run("experiment keepaway --config " + config.string() + " --out " + out.string(), &output), 2);
  EXPECT_NE(output.find("13^19"), std::string::npos) << output;
  EXPECT_NE(output.find("master"), std::string::npos) << output;
  EXPECT_FALSE(fs::exists(out / "experiment.json"));
}

TEST_F(KeepawayExperiment, ConfigValuesAreCheckedInTheirTypeAndRange) {
  for (const char* bad : {R"({"transfer_trials": 2.5})", R"({"transfer_trials": true})", R"({"seed": -5})", R"({"transfer_trials": 8589934592})",
                          R"({"max_hours": -1})", R"({"transition": "episode"})", R"({"grid": {"hidden": [[3]]}})", R"({"treshold_seconds": 9})",
                          R"({"searchers": {"gmae": {}}})"}) {
    const fs::path config = dir_.file("bad.json");
    game::write_file_atomically(config.string(), std::string(bad));
    std::string output;
    EXPECT_EQ(run("experiment keepaway --config " + config.string() + " --out " + dir_.file("bad"), &output), 2) << bad;
    EXPECT_NE(output.find(config.string()), std::string::npos) << bad << ": " << output;
  }
}

}  // namespace
