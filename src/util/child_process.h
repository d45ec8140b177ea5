#pragma once
// Running another program without a shell: the program and its arguments are an argument
// vector handed to posix_spawn, so no character of a path or a value (a quote, a semicolon, a
// space) can become a command. The project never starts a shell (tools/check-safety, run by
// the suite, fails on any call that would); this is the one way it starts a process.

#include <string>
#include <utility>
#include <vector>

namespace game {

struct ChildOptions {
  // Set in the child's environment on top of the parent's (a variable named here replaces the
  // parent's value).
  std::vector<std::pair<std::string, std::string>> environment;
  // Where the child's stdout and stderr go: "" inherits the parent's; otherwise the file is
  // created or truncated ("/dev/null" discards).
  std::string stdout_path, stderr_path;
  bool stderr_to_stdout = false;  // stderr goes wherever stdout goes
  bool capture_stdout = false;    // stdout comes back in ChildResult::out (stdout_path unused)
};

struct ChildResult {
  // The exit status; 128 + the signal's number when a signal ended the child (as a shell
  // reports it); 127 when the program could not be started.
  int status = 0;
  std::string out;  // stdout, with capture_stdout
  bool signaled = false;
};

// Starts argv[0] (a path; or a bare name looked up in PATH) with argv, waits for it and
// returns how it ended. Throws IoError when argv is empty or the process cannot be created.
ChildResult run_child(const std::vector<std::string>& argv, const ChildOptions& options = {});

// Starts it without waiting (capture_stdout is not taken here): the child's pid, or -1 when it
// could not be started. wait_child() reaps it.
int start_child(const std::vector<std::string>& argv, const ChildOptions& options = {});
// Waits for child `pid` to end: its status as run_child gives it.
ChildResult wait_child(int pid);

// The folder that holds the running executable (/proc/self/exe), without a trailing slash.
std::string executable_folder();

}  // namespace game
