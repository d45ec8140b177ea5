#pragma once
// Killing a running `game` command at a stage and checking what it left: for the end-to-end
// resume tests of both experiments. Needs GAME_BINARY defined to the game executable.

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <thread>

#include "child_support.h"
#include "experiments/runner/run_lock.h"
#include "util/atomic_file.h"

namespace game::testing {

namespace fs = std::filesystem;

// A file's bytes and modification time.
struct Stamp {
  std::string content;
  fs::file_time_type written;
  bool operator==(const Stamp& o) const { return content == o.content && written == o.written; }
};

// Calls visit(entry, name) for each finished output of a run folder (name relative to `out`).
template <typename Visit>
void for_each_finished_file(const fs::path& out, const Visit& visit) {
  for (const auto& entry : fs::recursive_directory_iterator(out)) {
    const std::string name = fs::relative(entry.path(), out).string();
    // Temporary files are unfinished; experiment.json, the folder's claim, is rewritten by
    // every run with the same content; the lock is the killed run's, taken over by the next.
    if (!entry.is_regular_file() || name.find(".tmp.") != std::string::npos || name == "experiment.json" || name == RunFolderLock::kFileName)
      continue;
    visit(entry, name);
  }
}

inline std::map<std::string, Stamp> finished_files(const fs::path& out) {
  std::map<std::string, Stamp> files;
  for_each_finished_file(out, [&](const fs::directory_entry& entry, const std::string& name) {
    files[name] = {game::read_file(entry.path().string()), fs::last_write_time(entry.path())};
  });
  return files;
}

// How many finished outputs the folder holds, without reading them.
inline std::size_t finished_file_count(const fs::path& out) {
  std::size_t count = 0;
  for_each_finished_file(out, [&](const fs::directory_entry&, const std::string&) { ++count; });
  return count;
}

// Starts `command` (game's arguments) in the background, its stderr into `err`; returns the
// game process's pid.
inline pid_t start_game(const std::string& command, const std::string& err = "/dev/null") {
  ChildOptions options;
  options.stdout_path = "/dev/null";
  options.stderr_path = err;
  const pid_t child = start_child(command_line(GAME_BINARY, command), options);
  EXPECT_GT(child, 0) << "cannot start " << GAME_BINARY;
  return child;
}

// Starts `command` (game's arguments, writing into `out`) and SIGKILLs it as soon as `ready`
// holds. Fails the test if the run ended before the kill.
inline void run_and_kill(const std::string& command, const fs::path& out, const std::function<bool()>& ready, const std::string& stage) {
  const pid_t child = start_game(command);
  bool killed = false;
  int status = 0;
  // Polls until the stage is reached or the run ends (at most about 4 minutes, inside the
  // test's TIMEOUT; a loaded machine can take tens of seconds per stage).
  for (int i = 0; i < 48000 && !killed; ++i) {
    if (ready()) {
      killed = kill(child, SIGKILL) == 0;
      break;
    }
    if (waitpid(child, &status, WNOHANG) == child) break;  // ended before the stage was reached
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (killed)
    waitpid(child, &status, 0);
  else if (waitpid(child, &status, WNOHANG) == 0) {  // still running after the whole wait: stop it, and say so
    kill(child, SIGKILL);
    waitpid(child, &status, 0);
    FAIL() << "the " << stage << " stage was not reached within the wait";
  }
  ASSERT_TRUE(killed && WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the kill in the " << stage << " stage missed: the run ended first";
  ASSERT_FALSE(fs::exists(out / "summary.json")) << stage;
}

}  // namespace game::testing
