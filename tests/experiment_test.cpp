// The experiment runner end to end on a tiny config. One run (the ctest fixture
// Experiment.TinyRun..., into build/tests/fixtures/tiny) is shared: it is checked for a complete
// report whose Table I and rank-sum rows are recomputed from the JSON files, and the other tests
// compare against it: refusals of its folder, resume after kills in the models, search and
// transfer stages, and --force with another thread count giving the same results.

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "child_support.h"
#include "run_and_kill.h"
#include "stats/rank_sum.h"
#include "stats/summary.h"
#include "test_support.h"
#include "util/atomic_file.h"

namespace {

namespace fs = std::filesystem;
using game::testing::finished_file_count;
using game::testing::finished_files;
using game::testing::run_and_kill;
using game::testing::ScratchDir;
using game::testing::Stamp;

const char* kTinyConfig = R"({"source_episodes": 20, "target_exploration_episodes": 3, "folds": 2,
  "grid": {"hidden_layers": [[8]], "activations": ["relu"], "learning_rates": [0.01], "epochs": [3], "refit_restarts": 1},
  "search_trials": 2, "transfer_trials": 4, "curve_episodes": 20, "max_episodes": 80,
  "tuning": {"alpha": [0.2, 0.75], "lambda": [0.9], "seeds": 1, "episodes": 10}})";

const fs::path kFixture = fs::path(GAME_FIXTURE_DIR) / "tiny";
std::string tiny_config() { return (kFixture / "tiny.json").string(); }
std::string tiny_out() { return (kFixture / "mc").string(); }

int run(const std::string& args) { return game::testing::run_program(GAME_BINARY, args); }

// The exit status of `argv` (with `environment` set), its stderr in *err (and err_file).
int run_capturing(const std::vector<std::string>& argv, const fs::path& err_file, std::string* err,
                  const std::vector<std::pair<std::string, std::string>>& environment = {}) {
  game::ChildOptions options;
  options.stdout_path = "/dev/null";
  options.stderr_path = err_file.string();
  options.environment = environment;
  const int status = game::run_child(argv, options).status;
  *err = game::read_file(err_file.string());
  return status;
}

nlohmann::json json_of(const fs::path& file) { return nlohmann::json::parse(game::read_file(file.string())); }

// Every trial file, search file and the summary, as text (none of them holds a wall time but
// the searches' seconds, which are dropped).
std::map<std::string, std::string> results_of(const fs::path& out) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(out / "transfer"))
    if (entry.is_regular_file()) files[fs::relative(entry.path(), out).string()] = game::read_file(entry.path().string());
  for (const char* algorithm : {"game", "rmhc", "master", "exact-actions", "map-elites"}) {
    auto search = json_of(out / "search" / (std::string(algorithm) + ".json"));
    for (auto& t : search["trials"]) t.erase("seconds");
    files[std::string("search/") + algorithm] = search.dump();
  }
  files["summary.json"] = game::read_file((out / "summary.json").string());
  files["d_target.pt"] = game::read_file((out / "d_target.pt").string());  // explored in parts over the ranks
  return files;
}

TEST(Experiment, TinyRunProducesACompleteReport) {
  fs::remove_all(kFixture);
  fs::create_directories(kFixture);
  game::write_file_atomically(tiny_config(), std::string(kTinyConfig));
  const std::string out = tiny_out();
  ASSERT_EQ(run("experiment mountain-car --threads 2 --config " + tiny_config() + " --out " + out), 0);
  for (const char* file : {"report.md", "figure1.png", "figure3.png", "map_elites.png", "summary.json", "models.pt", "d_source.pt", "d_target.pt",
                           "search/game.json", "search/rmhc.json", "search/master.json", "search/exact-actions.json", "search/map-elites.json"})
    EXPECT_TRUE(fs::exists(fs::path(out) / file)) << file;
  const auto summary = json_of(fs::path(out) / "summary.json");
  EXPECT_EQ(summary["hypotheses"].size(), 5u);
  // MASTER's blend is an agent of its own, every agent went through the tuning grid.
  bool blend = false;
  for (const auto& agent : summary["transfer"]) {
    blend |= agent["agent"] == "master-blend" && agent["method"] == "master blend";
    EXPECT_EQ(agent["tuning"].size(), 2u) << agent["agent"];
    EXPECT_TRUE(fs::exists(fs::path(out) / "tuning" / (agent["agent"].get<std::string>() + ".json"))) << agent["agent"];
    if (agent["agent"] == "no-transfer") {
      EXPECT_EQ(agent["sarsa"]["alpha"], 0.75);  // kept, whatever the grid says
    }
  }
  EXPECT_TRUE(blend);
  const std::string report = game::read_file(out + "/report.md");
  for (const char* section : {"## Table I", "## Target agents' settings", "### Tuning grids", "## Time to threshold", "keep falling",
                              "## Rank-sum tests", "## Hypotheses", "figure3.png"})
    EXPECT_NE(report.find(section), std::string::npos) << section;

  // Table I recomputed from the search files (the paper's three searchers and the two beyond
  // it, in the registry's order): mean comparisons, FEs and network tuples to the best, the
  // trials that found the overall best, the best fitness; the same numbers in the report.
  const std::map<std::string, std::string> names{
      {"game", "GAME"}, {"rmhc", "GAME-RMHC"}, {"master", "MASTER"}, {"exact-actions", "exact actions"}, {"map-elites", "MAP-Elites"}};
  const std::vector<std::string> algorithms{"game", "rmhc", "master", "exact-actions", "map-elites"};
  std::map<std::string, nlohmann::json> searches;
  double overall = 0;
  for (const std::string& algorithm : algorithms) {
    searches[algorithm] = json_of(fs::path(out) / "search" / (std::string(algorithm) + ".json"));
    for (const auto& t : searches[algorithm]["trials"]) overall = std::max(overall, t["fitness"].get<double>());
  }
  ASSERT_EQ(summary["table1"].size(), algorithms.size());
  int row_index = 0;
  for (const std::string& algorithm : algorithms) {
    const auto& trials = searches[algorithm]["trials"];
    const std::size_t n = trials.size();  // 2 search trials; MASTER, deterministic, runs once
    ASSERT_EQ(n, algorithm == "master" ? 1u : 2u) << algorithm;
    double fes = 0, comparisons = 0, tuples = 0, best = 0;
    int found = 0;
    for (const auto& t : trials) {
      fes += t["fes_to_best"].get<double>() / static_cast<double>(n);
      comparisons += t["comparisons_to_best"].get<double>() / static_cast<double>(n);
      tuples += t["network_tuples_to_best"].get<double>() / static_cast<double>(n);
      best = std::max(best, t["fitness"].get<double>());
      found += std::abs(t["fitness"].get<double>() - overall) < 1e-12;
    }
    const auto& row = summary["table1"][static_cast<std::size_t>(row_index++)];
    EXPECT_EQ(row["algorithm"], algorithm);
    EXPECT_DOUBLE_EQ(row["mean_fes_to_best"].get<double>(), fes) << algorithm;
    EXPECT_DOUBLE_EQ(row["mean_comparisons_to_best"].get<double>(), comparisons) << algorithm;
    EXPECT_DOUBLE_EQ(row["mean_network_tuples_to_best"].get<double>(), tuples) << algorithm;
    EXPECT_DOUBLE_EQ(row["best_fitness"].get<double>(), best) << algorithm;
    EXPECT_EQ(row["found_best"], found) << algorithm;
    const std::string line =
        fmt::format("| {} | {} | {:.1f} | {:.1f} | {:.3g} | {}/{} | {:.6f} |", names.at(algorithm), n, comparisons, fes, tuples, found, n, best);
    EXPECT_NE(report.find(line), std::string::npos) << "report lacks the Table I row " << line;
  }
  EXPECT_EQ(summary["table1"][2]["mean_fes_to_best"], 240.0);  // MASTER: always all its FEs

  // The rank-sum rows recomputed from the trial files: each agent's steps to threshold.
  std::map<std::string, std::vector<double>> times;
  for (const auto& agent : summary["transfer"]) {
    const std::string name = agent["agent"];
    for (int t = 0; t < 4; ++t)
      times[name].push_back(json_of(fs::path(out) / "transfer" / name / fmt::format("trial-{:03d}.json", t))["steps_to_threshold"].get<double>());
    EXPECT_DOUBLE_EQ(agent["mean_steps"].get<double>(), game::summarize(times[name]).mean) << name;
    EXPECT_DOUBLE_EQ(agent["median_steps"].get<double>(), game::summarize(times[name]).median) << name;
  }
  ASSERT_GE(summary["tests"].size(), 4u);
  for (const auto& t : summary["tests"]) {
    const std::string a = t["a"], b = t["b"];
    ASSERT_TRUE(times.count(a) && times.count(b)) << a << " vs " << b;
    const game::RankSumResult r = game::rank_sum_test(times[a], times[b]);
    EXPECT_DOUBLE_EQ(t["u"].get<double>(), r.u) << a << " vs " << b;
    EXPECT_DOUBLE_EQ(t["p"].get<double>(), r.p) << a << " vs " << b;
    EXPECT_EQ(t["method"], r.method);
    const double ma = game::summarize(times[a]).median, mb = game::summarize(times[b]).median;
    EXPECT_DOUBLE_EQ(t["median_a"].get<double>(), ma);
    EXPECT_EQ(t["a_faster_significantly"], r.p < 0.05 && ma < mb);
    const std::string line = fmt::format("| {} | {} | {} | {} | {:g} | {:.3g} | {} | {:g} | {:g} |", t["hypothesis"].get<std::string>(),
                                         t["claim"].get<std::string>(), a, b, r.u, r.p, r.method, ma, mb);
    EXPECT_NE(report.find(line), std::string::npos) << "report lacks the rank-sum row " << line;
  }
}

TEST(Experiment, RefusesTheFolderWithoutResumeAndAnotherConfig) {
  ASSERT_TRUE(fs::exists(fs::path(tiny_out()) / "summary.json")) << "needs the fixture Experiment.TinyRunProducesACompleteReport";
  EXPECT_EQ(run("experiment mountain-car --config " + tiny_config() + " --out " + tiny_out()), 2);
  EXPECT_EQ(run("experiment mountain-car --out " + tiny_out()), 2);  // the default config is another one
}

int transfer_trials_in(const fs::path& out) {
  int trials = 0;
  if (fs::exists(out / "transfer"))
    for (const auto& entry : fs::recursive_directory_iterator(out / "transfer"))
      trials += entry.is_regular_file() && entry.path().extension() == ".json";
  return trials;
}

std::string tiny_run(const fs::path& out, const std::string& extra = "") {
  return "experiment mountain-car --threads 2 --config " + tiny_config() + " --out " + out.string() + extra;
}

TEST(Experiment, ResumeAfterKillsInTheModelsSearchAndTransferStagesGivesTheSameResults) {
  ASSERT_TRUE(fs::exists(fs::path(tiny_out()) / "summary.json")) << "needs the fixture Experiment.TinyRunProducesACompleteReport";
  ScratchDir dir;
  const fs::path cut = dir.file("cut");
  std::vector<std::map<std::string, Stamp>> before_kills;
  // Models: the target data is written, the networks are not yet.
  run_and_kill(
      tiny_run(cut), cut, [&] { return fs::exists(cut / "d_target.pt"); }, "models");
  before_kills.push_back(finished_files(cut));
  // Search: the networks are written, a search is under way.
  run_and_kill(
      tiny_run(cut, " --resume"), cut, [&] { return fs::exists(cut / "models.pt"); }, "search");
  before_kills.push_back(finished_files(cut));
  // Transfer: some trials are written.
  run_and_kill(
      tiny_run(cut, " --resume"), cut, [&] { return transfer_trials_in(cut) >= 2; }, "transfer");
  before_kills.push_back(finished_files(cut));
  ASSERT_LT(transfer_trials_in(cut), 4 * 5);
  EXPECT_TRUE(fs::exists(cut / game::RunFolderLock::kFileName));  // the killed run's lock, stale: each resume took it over

  ASSERT_EQ(run("experiment mountain-car --threads 2 --config " + tiny_config() + " --out " + cut.string() + " --resume"), 0);
  EXPECT_EQ(results_of(cut), results_of(tiny_out()));
  EXPECT_FALSE(fs::exists(cut / game::RunFolderLock::kFileName));  // released at the end
  // What was finished before each kill is kept as it was: not rewritten, not recomputed.
  const auto after = finished_files(cut);
  for (std::size_t k = 0; k < before_kills.size(); ++k)
    for (const auto& [name, stamp] : before_kills[k]) {
      ASSERT_TRUE(after.count(name)) << name;
      EXPECT_EQ(after.at(name).content, stamp.content) << name << " changed after kill " << k + 1;
      EXPECT_TRUE(after.at(name) == stamp) << name << " was rewritten after kill " << k + 1;
    }
}

// No temporary, and no lock, left in a run folder.
std::vector<std::string> leftovers_in(const fs::path& out) {
  std::vector<std::string> found;
  for (const auto& entry : fs::recursive_directory_iterator(out)) {
    const std::string name = entry.path().filename().string();
    if (name.find(".tmp.") != std::string::npos || name == game::RunFolderLock::kFileName) found.push_back(name);
  }
  return found;
}

// SIGKILL at each of a run's first 20 outputs after its claim of the folder: a fresh run dies
// as output k, complete in its temporary file, is about to be renamed into place
// (util/fault_injection.h), then a resume finishes it with the uninterrupted fixture's results.
TEST(Experiment, KilledAtEachOfTwentyOutputsAndResumedGivesTheSameResults) {
  ASSERT_TRUE(fs::exists(fs::path(tiny_out()) / "summary.json")) << "needs the fixture Experiment.TinyRunProducesACompleteReport";
  ScratchDir dir;
  const auto expected = results_of(tiny_out());
  std::set<std::size_t> finished_counts;
  for (int output = 2; output <= 21; ++output) {  // output 1 is experiment.json, the claim
    const fs::path out = dir.file(fmt::format("killed-at-{}", output));
    const int code = game::testing::run_program(GAME_BINARY, tiny_run(out), "/dev/null", {{"GAME_FAULT_KILL_AT_WRITE", std::to_string(output)}});
    ASSERT_EQ(code, 128 + SIGKILL) << "the run was not killed at output " << output;
    finished_counts.insert(finished_file_count(out));
    ASSERT_EQ(run(tiny_run(out, " --resume")), 0) << "output " << output;
    EXPECT_EQ(results_of(out), expected) << "killed at output " << output;
    EXPECT_TRUE(leftovers_in(out).empty()) << "killed at output " << output << ": " << leftovers_in(out).front();
    fs::remove_all(out);
  }
  EXPECT_GE(finished_counts.size(), 10u);  // the kills fell at many different points of the run
}

// Ctrl-C stops a run cleanly: exit 130, one line, no temporaries or lock left; --resume ends
// with the fixture's results.
TEST(Experiment, SigintStopsCleanlyAndTheRunResumes) {
  ASSERT_TRUE(fs::exists(fs::path(tiny_out()) / "summary.json")) << "needs the fixture Experiment.TinyRunProducesACompleteReport";
  ScratchDir dir;
  const fs::path out = dir.file("interrupted");
  const pid_t child = game::testing::start_game(tiny_run(out), dir.file("stderr.txt"));
  for (int i = 0; i < 24000 && !fs::exists(out / "models.pt"); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_TRUE(fs::exists(out / "models.pt"));
  kill(child, SIGINT);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << "ended by a signal, not by the handler";
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const std::string err = game::read_file(dir.file("stderr.txt"));
  EXPECT_NE(err.find("game: interrupted (SIGINT): finished outputs are kept; run again with --resume to go on\n"), std::string::npos) << err;
  EXPECT_TRUE(leftovers_in(out).empty()) << leftovers_in(out).front();
  ASSERT_EQ(run(tiny_run(out, " --resume")), 0);
  EXPECT_EQ(results_of(out), results_of(tiny_out()));
}

TEST(Experiment, ForceReplacesAnotherRunAndOneThreadGivesTheSameResults) {
  ASSERT_TRUE(fs::exists(fs::path(tiny_out()) / "summary.json")) << "needs the fixture Experiment.TinyRunProducesACompleteReport";
  ScratchDir dir;
  const fs::path out = dir.file("forced");
  fs::create_directories(out);
  game::write_file_atomically((out / "experiment.json").string(), std::string(R"({"experiment": "another"})"));
  game::write_file_atomically((out / "stale.txt").string(), std::string("left by another run"));
  EXPECT_EQ(run("experiment mountain-car --threads 1 --config " + tiny_config() + " --out " + out.string()), 2);  // not without --force
  ASSERT_EQ(run("experiment mountain-car --threads 1 --force --config " + tiny_config() + " --out " + out.string()), 0);
  EXPECT_FALSE(fs::exists(out / "stale.txt"));
  // One thread (this run) and two (the fixture): the same files, bit for bit.
  EXPECT_EQ(results_of(out), results_of(tiny_out()));
}

// --out is a folder's name and nothing else, whatever it holds: quotes, a semicolon and a shell
// command (the report was drawn through a shell, so this ran `touch`, and "bob's run" ran the
// whole experiment and then failed). The run ends with its report and the fixture's results.
TEST(Experiment, AnOutFolderWithQuotesAndACommandInItsNameIsOnlyAName) {
  ASSERT_TRUE(fs::exists(fs::path(tiny_out()) / "summary.json")) << "needs the fixture Experiment.TinyRunProducesACompleteReport";
  ScratchDir dir;
  const fs::path planted = dir.path() / "PWNED";
  const fs::path out = dir.path() / ("bob's run'; touch " + planted.string() + "; echo '");
  std::string err;
  ASSERT_EQ(run_capturing({GAME_BINARY, "experiment", "mountain-car", "--threads", "2", "--config", tiny_config(), "--out", out.string()},
                          dir.file("err"), &err),
            0)
      << err;
  EXPECT_FALSE(fs::exists(planted)) << "a shell ran the name's command";
  EXPECT_TRUE(fs::exists(out / "report.md"));
  EXPECT_TRUE(fs::exists(out / "figure1.png"));
  EXPECT_EQ(results_of(out), results_of(tiny_out()));
}

// A search file is checked when a resume reads it back: emptied, nulled or edited into other
// JSON, it is refused naming the file and what is wrong ("trials": [] segfaulted; null, {} or 5
// gave errors that did not name the file).
TEST(Experiment, AnEditedSearchFileIsRefusedOnResumeNamingItAndTheField) {
  ASSERT_TRUE(fs::exists(fs::path(tiny_out()) / "summary.json")) << "needs the fixture Experiment.TinyRunProducesACompleteReport";
  ScratchDir dir;
  const fs::path out = dir.path() / "edited";
  fs::copy(tiny_out(), out, fs::copy_options::recursive);
  fs::remove(out / "summary.json");
  const fs::path search = out / "search" / "game.json";
  const nlohmann::json good = json_of(search);
  auto edited = [&](const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json j = good;
    edit(j);
    game::write_file_atomically(search.string(), j.dump());
    std::string err;
    EXPECT_EQ(run_capturing(game::testing::command_line(GAME_BINARY, "experiment mountain-car --resume --config " + tiny_config() + " --out " + out.string()),
                            dir.file("err"), &err),
              2);
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    return err;
  };
  const std::string file = search.string() + ": ";
  std::string e = edited([](nlohmann::json& j) { j["trials"] = nlohmann::json::array(); });
  EXPECT_NE(e.find(file + "the search 'trials' must be a list of the plan's 2 trials, got []"), std::string::npos) << e;
  EXPECT_NE(e.find("(remove it to run the search again)"), std::string::npos) << e;
  for (const nlohmann::json& bad : {nlohmann::json(nullptr), nlohmann::json::object(), nlohmann::json(5)}) {
    e = edited([&](nlohmann::json& j) { j["trials"] = bad; });
    EXPECT_NE(e.find(file + "the search 'trials' must be a list of the plan's 2 trials, got " + bad.dump()), std::string::npos) << e;
  }
  e = edited([](nlohmann::json& j) { j = nullptr; });
  EXPECT_NE(e.find(file + "the search must be a JSON object, got null"), std::string::npos) << e;
  e = edited([](nlohmann::json& j) { j["trials"][1]["state"] = {0, 1, 9, 0}; });  // MC2D has 2 variables
  EXPECT_NE(e.find(file + "trial 1 'state' must be a list of 4 integers in [0, 1], got [0,1,9,0]"), std::string::npos) << e;
  e = edited([](nlohmann::json& j) { j["trials"][0].erase("fitness"); });
  EXPECT_NE(e.find(file + "trial 0 has no 'fitness'"), std::string::npos) << e;
  // What Table I shows is re-derived: a fitness of 1e300 (or any other than its mapping's),
  // counters past their totals, and a description that is not its genes' (the report prints it:
  // markup in it went into report.md) are refused.
  e = edited([](nlohmann::json& j) { j["trials"][0]["fitness"] = 0.5; });
  EXPECT_NE(e.find(file + "trial 0 'fitness' 0.5 is not its mapping's fitness"), std::string::npos) << e;
  e = edited([](nlohmann::json& j) { j["trials"][0]["fitness"] = 1e300; });
  EXPECT_NE(e.find(file + "trial 0 'fitness' must be a number in"), std::string::npos) << e;
  e = edited([](nlohmann::json& j) { j["trials"][0]["fes_to_best"] = 1000000000000000LL; });
  EXPECT_NE(e.find(file + "trial 0 'fes_to_best' must be an integer in [0, "), std::string::npos) << e;
  e = edited([](nlohmann::json& j) { j["trials"][0]["description"] = "x` <img src=x onerror=alert(1)>\n\n# Injected heading"; });
  EXPECT_NE(e.find(file + "trial 0 'description' is not its genes' (edited?)"), std::string::npos) << e;
  game::write_file_atomically(search.string(), good.dump());
  ASSERT_EQ(run("experiment mountain-car --resume --config " + tiny_config() + " --out " + out.string()), 0);
  EXPECT_EQ(results_of(out), results_of(tiny_out()));
}

// Trial and tuning files are results a resume summarises: one edited into other values (a
// negative step count, an impossible best setting) is run again, with a note, and the run ends
// with the fixture's results; a dataset of another task in the folder is refused naming it.
TEST(Experiment, AnEditedTrialOrTuningFileIsRunAgainAndASwappedDatasetRefused) {
  ASSERT_TRUE(fs::exists(fs::path(tiny_out()) / "summary.json")) << "needs the fixture Experiment.TinyRunProducesACompleteReport";
  ScratchDir dir;
  const fs::path out = dir.path() / "edited";
  fs::copy(tiny_out(), out, fs::copy_options::recursive);
  fs::remove(out / "summary.json");
  const fs::path trial = out / "transfer" / "hand-coded" / "trial-000.json", tuning = out / "tuning" / "hand-coded.json";
  nlohmann::json t = json_of(trial), u = json_of(tuning);
  t["steps_to_threshold"] = -5;
  u["best_sarsa"] = {{"alpha", 10}, {"lambda", 1}, {"epsilon", 1}};
  game::write_file_atomically(trial.string(), t.dump());
  game::write_file_atomically(tuning.string(), u.dump());
  std::string err;
  ASSERT_EQ(run_capturing(game::testing::command_line(GAME_BINARY, "experiment mountain-car --resume --config " + tiny_config() + " --out " + out.string()),
                          dir.file("err"), &err),
            0)
      << err;
  EXPECT_NE(err.find(trial.string() + ": 'steps_to_threshold' must be an integer in [1, "), std::string::npos) << err;
  EXPECT_NE(err.find(tuning.string() + ": its table is not what its scores give (edited?); tuning hand-coded again"), std::string::npos) << err;
  EXPECT_EQ(results_of(out), results_of(tiny_out()));
  EXPECT_EQ(json_of(tuning), json_of(fs::path(tiny_out()) / "tuning" / "hand-coded.json"));

  fs::copy_file(out / "d_target.pt", out / "d_source.pt", fs::copy_options::overwrite_existing);
  EXPECT_EQ(run_capturing(game::testing::command_line(GAME_BINARY, "experiment mountain-car --resume --config " + tiny_config() + " --out " + out.string()),
                          dir.file("err"), &err),
            2);
  EXPECT_NE(err.find((out / "d_source.pt").string() + ": is of task 'mc3d', but this experiment's is 'mc2d'"), std::string::npos) << err;
}

// A second run in the folder of a running one (fresh, --resume or --force) refuses, naming the
// first one's pid, and leaves it be: the first ends with the fixture's results.
TEST(Experiment, ASecondRunBesideARunningOneRefusesNamingItsPid) {
  ASSERT_TRUE(fs::exists(fs::path(tiny_out()) / "summary.json")) << "needs the fixture Experiment.TinyRunProducesACompleteReport";
  ScratchDir dir;
  const fs::path out = dir.file("busy");
  const pid_t first = game::testing::start_game(tiny_run(out));
  for (int i = 0; i < 12000 && !fs::exists(out / "experiment.json"); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  // Stopped (still alive, holding its lock) while the others try, so it cannot finish first.
  kill(first, SIGSTOP);
  const bool locked = fs::exists(out / game::RunFolderLock::kFileName);
  if (!locked) kill(first, SIGCONT);
  ASSERT_TRUE(locked) << "the first run did not take the lock";
  for (const char* mode : {"", " --resume", " --force"}) {
    std::string err;
    EXPECT_EQ(run_capturing(game::testing::command_line(GAME_BINARY, tiny_run(out, mode)), dir.file("err"), &err), 2) << mode;
    EXPECT_NE(err.find("another game run holds it (pid " + std::to_string(first) + ")"), std::string::npos) << mode << ": " << err;
  }
  kill(first, SIGCONT);
  int status = 0;
  ASSERT_EQ(waitpid(first, &status, 0), first);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_EQ(results_of(out), results_of(tiny_out()));
  EXPECT_FALSE(fs::exists(out / game::RunFolderLock::kFileName));
}

// Over MPI (GAME_WITH_MPI): ranks x threads, the same files as one process; a failing rank;
// the island model. Each needs mpirun and is skipped without it.
#ifdef GAME_MPIRUN
// `game args` as `ranks` MPI ranks.
std::vector<std::string> mpirun(int ranks, const std::string& args) {
  std::vector<std::string> argv = {GAME_MPIRUN, "--allow-run-as-root", "--oversubscribe", "-np", std::to_string(ranks), GAME_BINARY};
  for (const std::string& word : game::testing::words(args)) argv.push_back(word);
  return argv;
}
#endif

TEST(Experiment, MpiTwoRanksGiveTheSameFilesAndResumeOneProcessRuns) {
#ifndef GAME_MPIRUN
  GTEST_SKIP() << "built without MPI (GAME_WITH_MPI=OFF)";
#else
  ASSERT_TRUE(fs::exists(fs::path(tiny_out()) / "summary.json")) << "needs the fixture Experiment.TinyRunProducesACompleteReport";
  ScratchDir dir;
  const fs::path out = dir.file("mpi");
  std::string err;
  ASSERT_EQ(
      run_capturing(mpirun(2, "experiment mountain-car --threads 1 --config " + tiny_config() + " --out " + out.string()), dir.file("err"), &err),
      0)
      << err;
  EXPECT_EQ(results_of(out), results_of(tiny_out()));
  // A one-process run cut short (its trials and one search removed) goes on over 2 ranks.
  const fs::path cut = dir.file("cut");
  fs::copy(tiny_out(), cut, fs::copy_options::recursive);
  fs::remove(cut / "search" / "rmhc.json");
  fs::remove(cut / "summary.json");
  for (const auto& agent : fs::directory_iterator(cut / "transfer")) fs::remove(agent.path() / "trial-001.json");
  ASSERT_EQ(run_capturing(mpirun(2, "experiment mountain-car --threads 1 --resume --config " + tiny_config() + " --out " + cut.string()),
                          dir.file("err"), &err),
            0)
      << err;
  EXPECT_EQ(results_of(cut), results_of(tiny_out()));
#endif
}

TEST(Experiment, MpiFailingRankStopsTheRunWithOneErrorAndItsTrialsResume) {
#ifndef GAME_MPIRUN
  GTEST_SKIP() << "built without MPI (GAME_WITH_MPI=OFF)";
#else
  ASSERT_TRUE(fs::exists(fs::path(tiny_out()) / "summary.json")) << "needs the fixture Experiment.TinyRunProducesACompleteReport";
  ScratchDir dir;
  const fs::path out = dir.file("failing");
  std::string err;
  // Rank 1 throws in its first transfer trial. The root hands every rank its first job before
  // its own threads start, so rank 1 gets one whatever the timing (a test that needed it to get
  // three of the 16 failed on a slower machine, where the root took nearly all of them).
  EXPECT_NE(run_capturing(mpirun(2, "experiment mountain-car --threads 1 --config " + tiny_config() + " --out " + out.string()), dir.file("err"), &err,
                          {{"GAME_TEST_RANK_FAILS", "transfer:0"}}),
            0);
  std::size_t errors = 0;
  for (std::size_t at = err.find("game: error:"); at != std::string::npos; at = err.find("game: error:", at + 1)) ++errors;
  EXPECT_EQ(errors, 1u) << err;
  EXPECT_NE(err.find("game: error: rank 1: failing as GAME_TEST_RANK_FAILS=transfer:0 asks"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  for (const char* algorithm : {"game", "rmhc", "master", "exact-actions", "map-elites"})  // the stages before stay on disk ...
    EXPECT_TRUE(fs::exists(out / "search" / (std::string(algorithm) + ".json"))) << algorithm;
  ASSERT_EQ(run("experiment mountain-car --threads 2 --resume --config " + tiny_config() + " --out " + out.string()), 0);
  EXPECT_EQ(results_of(out), results_of(tiny_out()));  // ... and the run goes on from them in one process
#endif
}

// The models' refit spreads its groups (one per chosen architecture) over the ranks beside the
// cross-validation: the bundle and its report are the one-process run's, wall times aside.
TEST(Experiment, MpiModelsTrainSpreadsTheRefitAndGivesTheOneProcessBundle) {
#ifndef GAME_MPIRUN
  GTEST_SKIP() << "built without MPI (GAME_WITH_MPI=OFF)";
#else
  ASSERT_TRUE(fs::exists(fs::path(tiny_out()) / "d_target.pt")) << "needs the fixture Experiment.TinyRunProducesACompleteReport";
  ScratchDir dir;
  fs::create_directories(dir.file("one"));
  fs::create_directories(dir.file("two"));
  game::write_file_atomically(dir.file("grid.json"), std::string(R"({"hidden_layers": [[4], [6]], "activations": ["relu", "tanh"],
    "learning_rates": [0.01, 0.05], "epochs": [2, 3], "refit_restarts": 2})"));
  const std::string args = fmt::format(" models train --data {}/d_target.pt --grid {} --folds 2 --threads 1 --out ", tiny_out(), dir.file("grid.json"));
  std::string err;
  ASSERT_EQ(run_capturing(game::testing::command_line(GAME_BINARY, args + dir.file("one") + "/models.pt"), dir.file("err"), &err), 0) << err;
  ASSERT_EQ(run_capturing(mpirun(2, args + dir.file("two") + "/models.pt"), dir.file("err"), &err), 0) << err;
  std::set<std::string> chosen;
  const nlohmann::json report = json_of(dir.file("one") + "/models.report.json");
  for (const auto& network : report["networks"]) chosen.insert(network["chosen"].dump());
  EXPECT_GE(chosen.size(), 2u) << "one refit group only: the test would not spread the refit";
  EXPECT_EQ(run_capturing({"/usr/bin/python3", GAME_SOURCE_DIR "/tests/slurm/same_run_files.py", dir.file("two"), dir.file("one")}, dir.file("err"), &err), 0)
      << err;
#endif
}

TEST(Experiment, MpiIslandGameIsTheSameOnTwoRanksMigratesAndKeepsTheTotalBudget) {
#ifndef GAME_MPIRUN
  GTEST_SKIP() << "built without MPI (GAME_WITH_MPI=OFF)";
#else
  ASSERT_TRUE(fs::exists(fs::path(tiny_out()) / "models.pt")) << "needs the fixture Experiment.TinyRunProducesACompleteReport";
  ScratchDir dir;
  const std::string args = fmt::format(
      " evolve --models {0}/models.pt --source {0}/d_source.pt --islands 2 --pop 6 --fes 101 --trials 2 --migration-interval 2 --threads 1 --out ",
      tiny_out());
  std::string err;
  ASSERT_EQ(run_capturing(game::testing::command_line(GAME_BINARY, args + dir.file("one.json")), dir.file("err"), &err), 0) << err;
  ASSERT_EQ(run_capturing(mpirun(2, args + dir.file("two.json")), dir.file("err"), &err), 0) << err;
  auto without_times = [](nlohmann::json j) {
    j.erase("ranks");
    for (auto& trial : j["trials"])
      for (auto& island : trial["islands"]) island.erase("seconds"), island.erase("rank");
    return j;
  };
  const nlohmann::json one = json_of(dir.file("one.json")), two = json_of(dir.file("two.json"));
  EXPECT_EQ(two["ranks"], 2);
  EXPECT_EQ(two["trials"][0]["islands"][1]["rank"], 1);
  EXPECT_EQ(without_times(one), without_times(two));
  for (const auto& trial : two["trials"]) {
    long fes = 0;
    for (const auto& island : trial["islands"]) fes += island["fes"].get<long>();
    EXPECT_EQ(fes, 101);
    EXPECT_EQ(trial["fes"], 101);
    EXPECT_FALSE(trial["migrations"].empty());
  }
#endif
}

}  // namespace
