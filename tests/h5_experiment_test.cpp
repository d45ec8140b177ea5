// `game experiment h5` end to end on a tiny study started from the tiny Mountain Car run (the
// ctest fixture of experiment_test): every score, benefit, correlation and figure is there;
// a run killed in its objective searches and again in its transfer trials resumes to the same
// files as the uninterrupted run; bad configs and folders are refused with one line; `game
// evolve --objective` searches a non-paper objective on the run's files.

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "run_and_kill.h"
#include "child_support.h"
#include "test_support.h"
#include "util/atomic_file.h"

namespace {

namespace fs = std::filesystem;
using game::testing::run_and_kill;
using game::testing::ScratchDir;

const char* kTinyStudy = R"({"domain": {"max_episodes": 10, "curve_episodes": 5}, "trials": 2, "candidates": {"per_state": 1},
  "scores": {"value_tuples": 200, "rollout_starts": 4, "rollout_horizon": 30}, "jump_episodes": 3, "auc_episodes": 5,
  "bootstrap": 200, "search": {"fes": 20}, "rerank": {"k": 2, "episodes": 3}})";

const fs::path kFixture = fs::path(GAME_FIXTURE_DIR) / "tiny";
const fs::path kStudy = fs::path(GAME_FIXTURE_DIR) / "tiny-h5";
std::string from_run() { return (kFixture / "mc").string(); }
std::string study_config() { return (kStudy / "h5.json").string(); }

int run(const std::string& args, const std::string& output = "/dev/null") { return game::testing::run_program(GAME_BINARY, args, output); }

nlohmann::json json_of(const fs::path& file) { return nlohmann::json::parse(game::read_file(file.string())); }

std::string study(const fs::path& out, const std::string& extra = "") {
  return "experiment h5 --domain mountain-car --threads 2 --from " + from_run() + " --config " + study_config() + " --out " + out.string() + extra;
}

// Every file a study leaves but its wall times (timings.json, the searches' seconds).
std::map<std::string, std::string> results_of(const fs::path& out) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(out)) {
    const std::string name = fs::relative(entry.path(), out).string();
    if (!entry.is_regular_file() || name == "timings.json" || entry.path().extension() == ".png") continue;
    if (name.rfind("search/", 0) == 0) {
      auto search = json_of(entry.path());
      for (auto& t : search["trials"]) t.erase("seconds");
      files[name] = search.dump();
    } else {
      files[name] = game::read_file(entry.path().string());
    }
  }
  return files;
}

TEST(H5Experiment, TinyStudyHasEveryScoreBenefitCorrelationAndFigure) {
  ASSERT_TRUE(fs::exists(fs::path(from_run()) / "summary.json")) << "needs the fixture Experiment.TinyRunProducesACompleteReport";
  fs::remove_all(kStudy);
  fs::create_directories(kStudy);
  game::write_file_atomically(study_config(), std::string(kTinyStudy));
  const fs::path out = kStudy / "out";
  ASSERT_EQ(run(study(out)), 0);
  const nlohmann::json summary = json_of(out / "summary.json");
  const std::vector<std::string> objectives{"fitness", "discriminative", "transferred-value", "model-rollout"};
  EXPECT_EQ(summary["objectives"], objectives);
  // 16 state mappings x 1 action mapping, plus the hand-coded mapping; searched and best ones may coincide.
  ASSERT_GE(summary["candidates"].size(), 17u);
  EXPECT_EQ(summary["candidates"][0]["name"], "hand-coded");
  for (const auto& c : summary["candidates"]) {
    for (const auto& o : objectives) EXPECT_TRUE(c["scores"][o].is_number()) << c["name"] << " " << o;
    EXPECT_EQ(c["times"].size(), 2u);
    EXPECT_TRUE(fs::exists(out / "transfer" / c["name"].get<std::string>() / "trial-001.json"));
  }
  ASSERT_EQ(summary["correlations"].size(), 12u);
  for (const auto& c : summary["correlations"]) {
    EXPECT_LE(c["low"].get<double>(), c["rho"].get<double>() + 1e-12) << c.dump();
    EXPECT_GE(c["high"].get<double>(), c["rho"].get<double>() - 1e-12) << c.dump();
  }
  EXPECT_EQ(summary["searched"].size(), 4u);
  EXPECT_EQ(summary["hypotheses"].size(), 4u);
  ASSERT_EQ(summary["rerank"].size(), 4u);  // one per objective
  for (const auto& r : summary["rerank"]) {
    EXPECT_EQ(r["looked"].size(), 2u);
    EXPECT_NEAR(r["reranked_time_with_cost"].get<double>(), r["reranked_time"].get<double>() + r["cost"].get<double>(), 1e-9);
  }
  for (const char* file : {"h5.csv", "report.md", "scores.json", "candidates.json", "scatter-fitness.png", "scatter-model-rollout.png",
                           "search/objective-transferred-value.json", "d_source.pt", "models.pt", "search/game.json"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
  const std::string report = game::read_file((out / "report.md").string());
  EXPECT_NE(report.find("| transferred-value | time_to_threshold |"), std::string::npos);
  EXPECT_EQ(std::count(report.begin(), report.end(), '\n') > 30, true);
}

TEST(H5Experiment, ResumesAfterKillsInTheSearchAndTransferStagesWithIdenticalFiles) {
  const fs::path whole = kStudy / "out";
  ASSERT_TRUE(fs::exists(whole / "summary.json")) << "needs H5Experiment.TinyStudyHasEveryScoreBenefitCorrelationAndFigure";
  ScratchDir dir;
  const fs::path cut = dir.path() / "cut";
  ASSERT_NO_FATAL_FAILURE(run_and_kill(
      study(cut), cut, [&] { return fs::exists(cut / "search" / "objective-discriminative.json"); }, "search"));
  auto trials_in = [&] {
    long n = 0;
    if (fs::exists(cut / "transfer"))
      for (const auto& e : fs::recursive_directory_iterator(cut / "transfer")) n += e.is_regular_file();
    return n;
  };
  ASSERT_NO_FATAL_FAILURE(run_and_kill(
      study(cut, " --resume"), cut, [&] { return trials_in() >= 3; }, "transfer"));
  ASSERT_EQ(run(study(cut, " --resume")), 0);
  EXPECT_EQ(results_of(cut), results_of(whole));
}

// Over 2 MPI ranks (GAME_WITH_MPI) the study leaves the files one process does.
TEST(H5Experiment, MpiTwoRanksGiveTheOneProcessFiles) {
#ifndef GAME_MPIRUN
  GTEST_SKIP() << "built without MPI (GAME_WITH_MPI=OFF)";
#else
  const fs::path whole = kStudy / "out";
  ASSERT_TRUE(fs::exists(whole / "summary.json")) << "needs H5Experiment.TinyStudyHasEveryScoreBenefitCorrelationAndFigure";
  ScratchDir dir;
  const fs::path out = dir.path() / "ranks";
  const std::string command = study(out);
  const std::string one_thread = command.substr(0, command.find(" --threads 2")) + " --threads 1" + command.substr(command.find(" --threads 2") + 12);
  ASSERT_EQ(game::testing::run_program(GAME_MPIRUN, "--allow-run-as-root --oversubscribe -np 2 " GAME_BINARY " " + one_thread), 0);
  EXPECT_EQ(results_of(out), results_of(whole));
#endif
}

TEST(H5Experiment, RefusesBadConfigsAndFoldersWithOneLine) {
  ASSERT_TRUE(fs::exists(fs::path(from_run()) / "summary.json")) << "needs the fixture Experiment.TinyRunProducesACompleteReport";
  ScratchDir dir;
  game::write_file_atomically(dir.file("bad.json"), R"({"trials": 0})");
  EXPECT_EQ(run("experiment h5 --domain mountain-car --from " + from_run() + " --config " + dir.file("bad.json") + " --out " + dir.file("o"),
                dir.file("err.txt")),
            2);
  EXPECT_NE(game::read_file(dir.file("err.txt")).find("'trials'"), std::string::npos) << game::read_file(dir.file("err.txt"));
  game::write_file_atomically(dir.file("bad2.json"), R"({"search": {"objectives": ["fitnes"]}})");
  EXPECT_EQ(run("experiment h5 --domain mountain-car --config " + dir.file("bad2.json") + " --out " + dir.file("o"), dir.file("err.txt")), 2);
  EXPECT_NE(game::read_file(dir.file("err.txt")).find("\"fitnes\""), std::string::npos) << game::read_file(dir.file("err.txt"));
  EXPECT_EQ(run("experiment h5 --domain mountain-car --from " + dir.file("nowhere") + " --out " + dir.file("o"), dir.file("err.txt")), 2);
  EXPECT_NE(game::read_file(dir.file("err.txt")).find("nowhere/experiment.json"), std::string::npos);
  EXPECT_EQ(run("experiment h5 --domain keepaway --from " + from_run() + " --out " + dir.file("o"), dir.file("err.txt")), 2);  // another domain's run
  // A key the reused datasets, models and searches depend on cannot change under them (the study
  // recorded the new value while it reused the old files); trial keys may.
  game::write_file_atomically(dir.file("patched.json"), R"({"domain": {"source_episodes": 999}})");
  EXPECT_EQ(run("experiment h5 --domain mountain-car --from " + from_run() + " --config " + dir.file("patched.json") + " --out " + dir.file("o"),
                dir.file("err.txt")),
            2);
  EXPECT_NE(game::read_file(dir.file("err.txt")).find("domain.source_episodes would be 999 where the run in --from"), std::string::npos)
      << game::read_file(dir.file("err.txt"));
  game::write_file_atomically(dir.file("twice.json"), R"({"search": {"objectives": ["discriminative", "discriminative"]}})");
  EXPECT_EQ(run("experiment h5 --domain mountain-car --config " + dir.file("twice.json") + " --out " + dir.file("o"), dir.file("err.txt")), 2);
  EXPECT_NE(game::read_file(dir.file("err.txt")).find("lists 'discriminative' twice"), std::string::npos) << game::read_file(dir.file("err.txt"));
  // A FIFO planted as a file the study imports is refused, not blocked on or half copied.
  const fs::path planted = dir.path() / "planted";
  fs::copy(from_run(), planted, fs::copy_options::recursive);
  fs::remove(planted / "d_source.pt");
  ASSERT_EQ(::mkfifo((planted / "d_source.pt").c_str(), 0600), 0);
  EXPECT_EQ(run("experiment h5 --domain mountain-car --from " + planted.string() + " --config " + study_config() + " --out " + dir.file("o2"),
                dir.file("err.txt")),
            2);
  EXPECT_NE(game::read_file(dir.file("err.txt")).find("d_source.pt: is a FIFO (named pipe), not a regular file"), std::string::npos)
      << game::read_file(dir.file("err.txt"));
  EXPECT_FALSE(fs::exists(dir.path() / "o"));
}

TEST(H5Experiment, EvolveSearchesAnotherObjective) {
  ASSERT_TRUE(fs::exists(fs::path(from_run()) / "summary.json")) << "needs the fixture Experiment.TinyRunProducesACompleteReport";
  ScratchDir dir;
  const std::string files = " --models " + from_run() + "/models.pt --source " + from_run() + "/d_source.pt";
  ASSERT_EQ(run("evolve --algo game --fes 20 --trials 1 --objective transferred-value --value-tuples 100 --target " + from_run() +
                "/d_target.pt --agent " + from_run() + "/mc2d.agent" + files + " --out " + dir.file("tv.json")),
            0);
  const nlohmann::json j = json_of(dir.file("tv.json"));
  EXPECT_EQ(j["objective"], "transferred-value");
  EXPECT_LT(j["trials"][0]["fitness"].get<double>(), 0);  // minus a mean squared residual
  EXPECT_EQ(run("evolve --algo game --fes 20 --trials 1 --objective model-rollout" + files, dir.file("err.txt")), 2);  // needs --target, --agent
  EXPECT_NE(game::read_file(dir.file("err.txt")).find("--target"), std::string::npos);
  EXPECT_EQ(run("evolve --algo master --trials 1 --objective transferred-value --target " + from_run() + "/d_target.pt --agent " + from_run() +
                    "/mc2d.agent" + files,
                dir.file("err.txt")),
            2);  // not separable
  EXPECT_NE(game::read_file(dir.file("err.txt")).find("not single action"), std::string::npos) << game::read_file(dir.file("err.txt"));
  // A target dataset or an agent of another task is refused (it corrupted the heap: read with the
  // models' widths), by both objectives that take them.
  for (const char* objective : {"transferred-value", "model-rollout"}) {
    EXPECT_EQ(run(std::string("evolve --algo game --fes 5 --trials 1 --objective ") + objective + " --target " + from_run() + "/d_source.pt --agent " +
                      from_run() + "/mc2d.agent" + files,
                  dir.file("err.txt")),
              2);
    EXPECT_NE(game::read_file(dir.file("err.txt")).find("the target dataset is not of the models' task (task 'mc2d' vs 'mc3d'"), std::string::npos)
        << game::read_file(dir.file("err.txt"));
  }
  ASSERT_EQ(run("agent train --env mc3d --episodes 2 --out " + dir.file("mc3d.agent")), 0);
  EXPECT_EQ(run("evolve --algo game --fes 5 --trials 1 --objective transferred-value --target " + from_run() + "/d_target.pt --agent " +
                    dir.file("mc3d.agent") + files,
                dir.file("err.txt")),
            2);
  EXPECT_NE(game::read_file(dir.file("err.txt")).find("the source agent is not of the source dataset's task (task 'mc3d' vs 'mc2d'"), std::string::npos)
      << game::read_file(dir.file("err.txt"));
}

}  // namespace
