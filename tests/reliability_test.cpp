// Reliability under hostile input (issue 15): outputs that are not regular files, outputs that
// are inputs, two runs in one run folder, leftovers of an interrupted run, and flags out of
// range. The library pieces directly, the commands in-process through run_cli().

#include <gtest/gtest.h>

#include <ATen/Parallel.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "cli_in_process.h"
#include "experiments/runner/run_folder.h"
#include "experiments/runner/run_lock.h"
#include "game/cli.h"
#include "test_support.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/file_identity.h"
#include "util/json_text.h"
#include "util/memory_budget.h"

namespace {

namespace fs = std::filesystem;
using game::InputError;
using game::IoError;
using game::testing::expect_error;
using game::testing::message_of;
using game::testing::ScratchDir;

std::string host() {
  char name[256] = {};
  ::gethostname(name, sizeof(name) - 1);
  return name;
}

void write_text(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// ---- Class 1: an output must be a regular file or a new path; a symlink is replaced, never written through.

TEST(OutputFiles, AFifoOrAFolderIsRefusedWithWhatItIsAndLeftAsItWas) {
  ScratchDir dir;
  const std::string fifo = dir.file("fifo"), folder = dir.file("folder");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  fs::create_directory(folder);
  const std::string fifo_message = message_of<IoError>([&] { game::write_file_atomically(fifo, std::string("x")); });
  EXPECT_NE(fifo_message.find(fifo + ": is a FIFO"), std::string::npos) << fifo_message;
  EXPECT_NE(message_of<IoError>([&] { game::write_file_atomically(folder, std::string("x")); }).find(folder + ": is a folder"), std::string::npos);
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_TRUE(fs::is_directory(folder));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 2);  // no temporary left
  // A device is refused by the check alone (no write is tried on one here).
  EXPECT_NE(message_of<IoError>([] { game::check_output_file("/dev/null"); }).find("/dev/null: is a character device"), std::string::npos);
}

// A shared run folder whose report.md is a link to the user's own file (~/.bashrc) must not
// make the report land there: the link is replaced by the new file, its target left alone.
TEST(OutputFiles, ASymlinkIsReplacedAndItsTargetLeftAlone) {
  ScratchDir dir;
  fs::create_directory(dir.file("elsewhere"));
  const std::string target = dir.file("elsewhere/target.txt"), link = dir.file("link.txt"), dangling = dir.file("dangling.txt");
  write_text(target, "old");
  fs::create_symlink("elsewhere/target.txt", link);
  game::write_file_atomically(link, std::string("new"));
  EXPECT_FALSE(fs::is_symlink(link));
  EXPECT_EQ(game::read_file(link), "new");
  EXPECT_EQ(game::read_file(target), "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.file("elsewhere")), fs::directory_iterator()), 1);  // no temporary beside the target
  // A link to a file not there yet: the link becomes the file, nothing is made where it pointed.
  fs::create_symlink("made.txt", dangling);
  game::write_file_atomically(dangling, std::string("made"));
  EXPECT_FALSE(fs::is_symlink(dangling));
  EXPECT_EQ(game::read_file(dangling), "made");
  EXPECT_FALSE(fs::exists(dir.file("made.txt")));
  // A link to a folder is refused, naming both.
  fs::create_directory(dir.file("sub"));
  fs::create_symlink("sub", dir.file("to_sub"));
  const std::string message = message_of<IoError>([&] { game::write_file_atomically(dir.file("to_sub"), std::string("x")); });
  EXPECT_NE(message.find("is a folder (through the symlink to"), std::string::npos) << message;
}

// An input must be a regular file, said at once and by what it is: a folder, a FIFO (which
// would block the read until a writer came, for ever; a FIFO planted as a run's models.pt hung
// --resume), a device such as /dev/zero (which would be read until memory ran out).
TEST(InputFiles, WhatIsNotARegularFileIsRefusedAtOnceByWhatItIs) {
  ScratchDir dir;
  EXPECT_EQ(message_of<IoError>([&] { game::read_file(dir.path().string()); }),
            dir.path().string() + ": is a folder, not a regular file; an input must be a regular file");
  expect_error("agent eval --agent " + dir.path().string(), "is a folder, not a regular file");
  expect_error("models info " + dir.path().string(), "is a folder, not a regular file");
  const std::string fifo = dir.file("fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(message_of<IoError>([&] { game::read_file(fifo); }), fifo + ": is a FIFO (named pipe), not a regular file; an input must be a regular file");
  expect_error("data info " + fifo, fifo + ": is a FIFO (named pipe), not a regular file");
  expect_error("models info " + fifo, fifo + ": is a FIFO (named pipe), not a regular file");
  EXPECT_EQ(message_of<IoError>([&] { game::read_file("/dev/zero"); }), "/dev/zero: is a character device, not a regular file; an input must be a regular file");
  expect_error("data info /dev/zero", "/dev/zero: is a character device, not a regular file");
  expect_error("agent eval --agent /dev/zero", "/dev/zero: is a character device, not a regular file");
}

TEST(OutputFiles, CommandsRefuseAFifoOutputBeforeTheirWork) {
  ScratchDir dir;
  const std::string fifo = dir.file("fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_error("agent train --env mc2d --episodes 1 --out " + fifo, "--out: " + fifo + ": is a FIFO");
  expect_error("agent train --env mc2d --episodes 1 --curve " + fifo, "--curve: " + fifo + ": is a FIFO");
  expect_error("data collect --env mc2d --random --episodes 1 --out " + fifo, "--out: " + fifo + ": is a FIFO");
  EXPECT_TRUE(fs::is_fifo(fifo));
}

TEST(OutputFiles, TemporaryNamesAreRecognised) {
  EXPECT_TRUE(game::is_temporary_file_name("summary.json.tmp.1234.9f0a"));
  EXPECT_FALSE(game::is_temporary_file_name("summary.json"));
  EXPECT_FALSE(game::is_temporary_file_name("notes.tmp.txt"));
}

// ---- Class 4: an output that is an input, or two outputs that are one file.

TEST(FileIdentity, SpellingsLinksAndNewPathsOfOneFileAreTheSameFile) {
  ScratchDir dir;
  const std::string a = dir.file("a.pt");
  write_text(a, "data");
  fs::create_directory(dir.file("sub"));
  EXPECT_TRUE(game::same_file(a, dir.file("sub/../a.pt")));
  fs::create_hard_link(a, dir.file("hard.pt"));
  EXPECT_TRUE(game::same_file(a, dir.file("hard.pt")));
  fs::create_symlink("a.pt", dir.file("soft.pt"));
  EXPECT_TRUE(game::same_file(a, dir.file("soft.pt")));
  EXPECT_TRUE(game::same_file(dir.file("new.pt"), dir.file("sub/../new.pt")));
  EXPECT_FALSE(game::same_file(a, dir.file("new.pt")));
  EXPECT_FALSE(game::same_file(dir.file("new.pt"), dir.file("other.pt")));
}

TEST(FileIdentity, ClashesNameBothOptionsAndThePath) {
  const std::string message = message_of<InputError>([] {
    game::refuse_clashing_files({{"--data", "x.pt"}, {"--grid", ""}}, {{"--out", "./x.pt"}, {"--curve", ""}});
  });
  EXPECT_EQ(message, "--out and --data name the same file (./x.pt): the output would overwrite the input; give --out another path");
  EXPECT_NE(message_of<InputError>([] {
              game::refuse_clashing_files({}, {{"--out", "f"}, {"--curve", "f"}});
            }).find("--out and --curve"),
            std::string::npos);
  EXPECT_NO_THROW(game::refuse_clashing_files({{"--source", "d.pt"}, {"--target", "d.pt"}}, {{"--out", "r.json"}}));  // inputs may share
}

TEST(FileIdentity, CommandsRefuseAnOutputThatIsAnInputBeforeTheirWork) {
  ScratchDir dir;
  const std::string x = dir.file("x.pt");
  write_text(x, "precious");
  fs::create_hard_link(x, dir.file("same.pt"));
  expect_error("models train --data " + x + " --out " + x, "--out and --data name the same file");
  expect_error("models train --data " + x + " --out " + dir.file("same.pt"), "--out and --data name the same file");
  expect_error("data collect --agent " + x + " --out " + x, "--out and --agent name the same file");
  expect_error("agent train --env mc2d --episodes 1 --out " + dir.file("f") + " --curve " + dir.file("f"), "--out and --curve name the same file");
  expect_error("agent train --env keepaway-3v2 --init " + x + " --out " + x, "--out and --init name the same file");
  expect_error("agent transfer --source " + x + " --target-env keepaway-4v3 --mapping handcoded --out " + x, "--out and --source");
  expect_error("env rollout --env keepaway-3v2 --agent " + x + " --trace " + x, "--trace and --agent");
  expect_error("evolve --models " + dir.file("m.pt") + " --source " + x + " --out " + x, "--out and --source");
  expect_error("data collect --env mc2d --train --episodes 1 --out " + dir.file("d") + " --save-agent " + dir.file("d"), "--out and --save-agent");
  expect_error("experiment h5 --domain mountain-car --from " + dir.file("run") + " --out " + dir.file("run"), "--out and --from");
  EXPECT_EQ(game::read_file(x), "precious");
}

TEST(FileIdentity, AFailedModelsTrainLeavesNoBundle) {
  ScratchDir dir;
  // The report beside the bundle cannot be written (a folder is in its place): refused before
  // the training, so no bundle is left without its report.
  fs::create_directory(dir.file("m.report.json"));
  expect_error("models train --data " + dir.file("d.pt") + " --out " + dir.file("m.pt"), "the report (--out's .report.json)");
  EXPECT_FALSE(fs::exists(dir.file("m.pt")));
  // An output in a folder that does not exist (a link into one, or a path): refused before the
  // training too (it used to fail after it), no report left.
  const std::string data = dir.file("d3.pt"), grid = dir.file("grid.json");
  ASSERT_EQ(game::testing::game("data collect --env mc3d --episodes 2 --random --max-steps 1000 --seed 1 --out " + data).status, 0);
  write_text(grid, R"({"hidden_layers": [[6]], "activations": ["relu"], "learning_rates": [0.01], "epochs": [2], "refit_restarts": 1})");
  fs::create_symlink("nowhere/b.pt", dir.file("b.pt"));
  for (const std::string& out : {dir.file("b.pt"), dir.file("nodir/c.pt")}) {
    const auto failed = game::testing::game("models train --data " + data + " --grid " + grid + " --folds 0 --out " + out);
    EXPECT_EQ(failed.status, 2);
    EXPECT_NE(failed.error.find("does not exist (or is not a folder)"), std::string::npos) << failed.err;
    EXPECT_EQ(failed.err.find("models train"), std::string::npos) << "trained first: " << failed.err;  // no progress line
  }
  EXPECT_FALSE(fs::exists(dir.file("b.report.json")));
}

// ---- Class 7: one run at a time in a run folder.

// A child process that lives until killed, as another run holding the lock.
class LiveChild {
 public:
  LiveChild() : pid_(::fork()) {
    if (pid_ == 0) {
      ::pause();
      ::_exit(0);
    }
  }
  ~LiveChild() {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_;
};

// The pid of a process that has ended (and been reaped).
pid_t ended_pid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  ::waitpid(pid, nullptr, 0);
  return pid;
}

TEST(RunLock, ALiveOwnerIsRefusedByPidAndAStaleLockIsTakenOver) {
  using game::RunFolderLock;
  ScratchDir dir;
  const fs::path folder = dir.path() / "run", lock_file = folder / RunFolderLock::kFileName;
  const std::string ours = RunFolderLock::content_for(::getpid());
  {
    const RunFolderLock lock(folder);
    EXPECT_EQ(game::read_file(lock_file.string()), ours);
    std::istringstream fields(ours);
    std::string pid, lock_host, start, boot;
    EXPECT_TRUE(fields >> pid >> lock_host >> start >> boot) << ours;  // PID HOST START BOOT
    EXPECT_EQ(pid + " " + lock_host, std::to_string(::getpid()) + " " + host());
    const std::string message = message_of<InputError>([&] { RunFolderLock second(folder); });
    EXPECT_NE(message.find("(pid " + std::to_string(::getpid()) + ")"), std::string::npos) << message;
  }
  EXPECT_FALSE(fs::exists(lock_file));  // released

  const LiveChild child;
  write_text(lock_file.string(), RunFolderLock::content_for(child.pid()));
  EXPECT_NE(message_of<InputError>([&] { RunFolderLock lock(folder); }).find("(pid " + std::to_string(child.pid()) + ")"), std::string::npos);
  write_text(lock_file.string(), "1 another-host\n");
  EXPECT_NE(message_of<InputError>([&] { RunFolderLock lock(folder); }).find("pid 1 on host another-host"), std::string::npos);

  // Stale: a pid that has ended; a live pid that is another process than the lock's writer (pid
  // 1 with another start time, the child in another boot); an older "PID HOST" lock naming a
  // live process that is no game binary (pid 1 used to block the folder for good).
  std::string child_start, child_boot, ignored;
  std::istringstream(RunFolderLock::content_for(child.pid())) >> ignored >> ignored >> child_start >> child_boot;
  const pid_t gone = ended_pid();
  for (const std::string& stale :
       {std::to_string(gone) + " " + host() + " 1 " + child_boot + "\n", "1 " + host() + " 123456789 " + child_boot + "\n",
        std::to_string(child.pid()) + " " + host() + " " + child_start + " another-boot\n", "1 " + host() + "\n"}) {
    write_text(lock_file.string(), stale);
    ::testing::internal::CaptureStderr();
    {
      const RunFolderLock lock(folder);
      EXPECT_EQ(game::read_file(lock_file.string()), ours) << stale;
    }
    const std::string note = ::testing::internal::GetCapturedStderr();
    EXPECT_NE(note.find("taking over the lock of pid " + stale.substr(0, stale.find(' '))), std::string::npos) << stale << ": " << note;
    EXPECT_FALSE(fs::exists(lock_file));
  }

  // A run killed but not yet reaped by its parent (a zombie; under a pid 1 that never reaps, for
  // good) holds nothing.
  const pid_t zombie = ::fork();
  if (zombie == 0) ::_exit(0);
  siginfo_t info{};
  ASSERT_EQ(::waitid(P_PID, static_cast<id_t>(zombie), &info, WEXITED | WNOWAIT), 0);  // it has ended, and is left unreaped
  write_text(lock_file.string(), RunFolderLock::content_for(zombie));
  ::testing::internal::CaptureStderr();
  { const RunFolderLock lock(folder); }
  EXPECT_NE(::testing::internal::GetCapturedStderr().find("taking over the lock of pid " + std::to_string(zombie)), std::string::npos);
  ::waitpid(zombie, nullptr, 0);
}

TEST(RunLock, ExperimentBesideALiveRunRefusesFreshResumeAndForce) {
  ScratchDir dir;
  const std::string out = dir.file("run");
  fs::create_directory(out);
  const LiveChild child;
  const std::string lock_file = out + "/" + game::RunFolderLock::kFileName;
  write_text(lock_file, game::RunFolderLock::content_for(child.pid()));
  for (const char* mode : {"", " --resume", " --force"})
    expect_error(std::string("experiment mountain-car --out ") + out + mode, "another game run holds it (pid " + std::to_string(child.pid()) + ")");
  EXPECT_TRUE(fs::exists(lock_file));  // the live run's lock stays
  expect_error("experiment mountain-car --out " + lock_file, "is a file, not a folder");
  // A lock that is no file (a folder, a symlink) is said as such, not as a lock just taken.
  fs::remove(lock_file);
  fs::create_directory(lock_file);
  expect_error("experiment mountain-car --out " + out, lock_file + ": is not a lock file (a folder); remove it");
  // No folder, or a file in its way: one line naming it (not the standard library's error).
  expect_error("experiment mountain-car --out ''", "the run's folder is an empty path; --out names it");
  write_text(dir.file("plain"), "x");
  expect_error("experiment mountain-car --out " + dir.file("plain") + "/run", dir.file("plain") + "/run: cannot make this folder");
}

// ---- Class 6: a resume removes the temporaries of an interrupted run, and says how many.

TEST(RunFolder, AResumeRemovesLeftoverTemporariesAndCountsThem) {
  ScratchDir dir;
  const fs::path out = dir.path() / "run";
  const nlohmann::json identity = {{"experiment", "test"}, {"config", {{"seed", 1}}}};
  game::ExperimentOptions options;
  const game::RunFolderLock lock(out);
  game::claim_run_folder(out, identity, options, {"search", "transfer"});
  write_text((out / "summary.json.tmp.123.abc").string(), "{");
  write_text((out / "transfer" / "trial-000.json.tmp.9.ff").string(), "{");
  write_text((out / "transfer" / "trial-001.json").string(), "{}");
  options.resume = true;
  ::testing::internal::CaptureStderr();
  game::claim_run_folder(out, identity, options, {"search", "transfer"});
  const std::string note = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(note.find("removed 2 temporary file(s)"), std::string::npos) << note;
  EXPECT_FALSE(fs::exists(out / "summary.json.tmp.123.abc"));
  EXPECT_FALSE(fs::exists(out / "transfer" / "trial-000.json.tmp.9.ff"));
  EXPECT_TRUE(fs::exists(out / "transfer" / "trial-001.json"));
  EXPECT_TRUE(fs::exists(out / game::RunFolderLock::kFileName));  // --force and claims leave the lock
  options.force = true;
  game::claim_run_folder(out, identity, options, {"search", "transfer"});
  EXPECT_TRUE(fs::exists(out / game::RunFolderLock::kFileName));
  EXPECT_FALSE(fs::exists(out / "transfer" / "trial-001.json"));
}

// ---- Class 3: flags are range-checked in their declared type, never wrapped.

TEST(Flags, SeedIsADecimalUnsignedAndNothingElse) {
  for (const char* bad : {"-5", "2.5", "18446744073709551616", "0x10", "true", "' 7'"})
    expect_error(std::string("--seed ") + bad + " env rollout --env mc2d --steps 1", "--seed must be an integer in [0, 18446744073709551615]");
  EXPECT_EQ(game::testing::game("--seed 18446744073709551615 env rollout --env mc2d --steps 1").status, 0);
}

TEST(Flags, ThreadsAndCountsAreBounded) {
  expect_error("--threads 100000 env info --env mc2d", "--threads must be in [0, 1024]");
  expect_error("--threads -1 env info --env mc2d", "--threads must be in [0, 1024]");
  ScratchDir dir;
  // --trials 0 meant "the config's" without a word; now it is checked as the config's key.
  expect_error("experiment mountain-car --trials 0 --out " + dir.file("r"),
               "defaults with --trials: 'transfer_trials' must be an integer in [1, 100000], got 0");
  expect_error("experiment keepaway --trials 1000000 --out " + dir.file("r"), "'transfer_trials' must be an integer in [1, 100000]");
  expect_error("experiment h5 --domain mountain-car --trials 0 --out " + dir.file("r"), "'trials' must be an integer in [1, 10000], got 0");
  expect_error("experiment h5 --domain mountain-car --rerank -1 --out " + dir.file("r"), "--rerank must be >= 0");
  EXPECT_FALSE(fs::exists(dir.file("r")));
  expect_error("evolve --models m.pt --source s.pt --value-tuples -5", "--value-tuples");
  // LibTorch's intra-op pool at most a thread a core whatever --threads says (1024 cost a
  // minute of CPU to make), the count itself kept for the trials.
  EXPECT_EQ(game::cli::configure_threads(1024), 1024);
  EXPECT_LE(at::get_num_threads(), static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  game::cli::configure_threads(1);
  // An argument that is not UTF-8 (results record paths in JSON, which refused it after the work).
  expect_error("data collect --env mc2d --random --episodes 1 --out " + dir.file("run\xff.pt"), "is not valid UTF-8 (results record their paths in JSON");
  // --init's agent brings its own settings: a flag for them would be ignored without a word.
  expect_error("agent train --env keepaway-3v2 --hours 0.01 --init a.agent --alpha 0.5 --out " + dir.file("k.agent"),
               "--alpha: with --init the agent file's own tiling and learning settings apply");
}

// ---- Class 2: sizes checked before the work, with the estimate in the message.
TEST(Sizes, CountsThatCannotFitInMemoryOrEndAreRefusedUpFront) {
  ScratchDir dir;
  const std::string out = dir.file("d.pt");
  expect_error("data collect --env mc2d --random --episodes 2000000000 --out " + out,
               "data collect: about 1.03e+06 GiB (up to 2000000000 episodes x 5000 steps of tuples), more than this machine's");
  if (game::machine_memory_bytes() < 89ULL << 30)  // a bigger machine holds this curve
    expect_error("agent train --env mc2d --episodes 2000000000 --out " + dir.file("a.agent"),
                 "agent train: about 89.4 GiB (the learning curve of 2000000000 episodes, twice)");
  expect_error("agent train --env keepaway-3v2 --hours inf --out " + dir.file("k.agent"), "--hours: 'inf' is not a finite decimal number");
  expect_error("data collect --env keepaway-3v2 --random --hours 1e9 --out " + out, "--hours must be a number of simulated hours in (0, 100000]");
  EXPECT_FALSE(fs::exists(out));
  // An experiment whose datasets or search traces cannot fit is refused before it makes a folder.
  const std::string big = dir.file("big.json"), run = dir.file("run");
  game::write_file_atomically(big, std::string(R"({"source_episodes": 10000000})"));
  expect_error("experiment mountain-car --config " + big + " --out " + run, "experiment mountain-car: about 5.17e+03 GiB (datasets at their episodes' step caps");
  game::write_file_atomically(big, std::string(R"({"search_fes": 1000000000, "search_trials": 100000})"));
  expect_error("experiment keepaway --config " + big + " --out " + run, "lower the episode counts, search_fes or search_trials");
  EXPECT_FALSE(fs::exists(run));
  // A search's records (a trace value an FE) and a tuning grid's runs are estimated too.
  expect_error("evolve --models m.pt --source s.pt --fes 2147483647 --trials 1000",
               "evolve: about 1.28e+05 GiB (1000 trials' records with a trace value per FE, 2147483647 FEs each)");
  std::string alphas = "0.5";
  for (int k = 1; k < 100000; ++k) alphas += ", 0.5";
  game::write_file_atomically(big, R"({"tuning": {"alpha": [)" + alphas + R"(], "lambda": [0.9], "seeds": 3}})");
  expect_error("experiment mountain-car --config " + big + " --out " + run,
               "tuning: 1e+05 settings x 3 seeds = 3e+05 runs of 250 episodes per agent (7.5e+07 episodes), more than the 100000 runs");
  EXPECT_FALSE(fs::exists(run));
}

// ---- JSON from files is read strictly, and what an error quotes of it is short.
TEST(Json, DeepNestingDuplicateKeysAndHugeValuesAreOneShortLine) {
  ScratchDir dir;
  const std::string config = dir.file("c.json"), run = dir.file("run");
  game::write_file_atomically(config, std::string(100000, '[') + std::string(100000, ']'));  // segfaulted the reader
  expect_error("experiment mountain-car --config " + config + " --out " + run, config + ": not valid JSON (nested more than 256 deep)");
  game::write_file_atomically(config, std::string(R"({"seed": 1, "transfer_trials": 3, "seed": 2})"));  // the 1 was dropped unseen
  expect_error("experiment mountain-car --config " + config + " --out " + run, config + ": not valid JSON (the key 'seed' appears twice in one object)");
  game::write_file_atomically(config, R"({"searchers": ")" + std::string(20'000'000, 'x') + R"("})");  // was echoed whole
  const game::testing::Ran r = game::testing::game("experiment mountain-car --config " + config + " --out " + run);
  EXPECT_EQ(r.status, 2);
  EXPECT_LT(r.err.size(), 1000u) << r.err.substr(0, 300);
  EXPECT_NE(r.err.find("xxx... (20000002 characters)"), std::string::npos) << r.err.substr(0, 300);
  EXPECT_FALSE(fs::exists(run));
  EXPECT_EQ(game::brief_json(nlohmann::json(std::string(500, 'y')), 10), "\"yyyyyyyyy... (502 characters)");
}

// ---- Networks the kernels can compute: at least one hidden layer.
TEST(Grid, AShapeWithoutHiddenLayersIsRefused) {
  ScratchDir dir;
  game::write_file_atomically(dir.file("g.json"), std::string(R"({"hidden_layers": [[]], "activations": ["tanh"], "learning_rates": [0.1], "epochs": [2]})"));
  expect_error("models train --data d.pt --grid " + dir.file("g.json") + " --out " + dir.file("m.pt"),
               "hidden_layers: a shape needs at least one hidden layer, got []");
  EXPECT_FALSE(fs::exists(dir.file("m.pt")));
}

// ---- Class 8: messages that name what is wrong.

TEST(Messages, TasksOfOneNameSayHowTheyDiffer) {
  const game::TaskSpec task = game::testing::toy_task();
  game::TaskSpec wider = task;
  wider.state_variables[1].high = 2.0;
  EXPECT_EQ(task.difference(wider), "variable 'q' bounds [-1, 1] vs [-1, 2]");
  game::TaskSpec renamed = task;
  renamed.actions[1] = "Pull";
  EXPECT_EQ(task.difference(renamed), "actions [Stay, Push] vs [Stay, Pull]");
  EXPECT_EQ(task.difference(task), "");
}

}  // namespace
