#pragma once
// Running programs from tests as the project does, without a shell (util/child_process.h): a
// command's arguments are written as one string (command_words.h). No test starts /bin/sh.

#include <string>
#include <utility>
#include <vector>

#include "command_words.h"
#include "util/child_process.h"

namespace game::testing {

// `program` followed by the words of `args`.
inline std::vector<std::string> command_line(const std::string& program, const std::string& args) {
  std::vector<std::string> argv = words(args);
  argv.insert(argv.begin(), program);
  return argv;
}

// The exit status of `program args` (128 + signal when killed), its stdout and stderr into
// `output` (both; "/dev/null" by default), with `environment` set on top of ours.
inline int run_program(const std::string& program, const std::string& args, const std::string& output = "/dev/null",
                       std::vector<std::pair<std::string, std::string>> environment = {}) {
  ChildOptions options;
  options.stdout_path = output;
  options.stderr_to_stdout = true;
  options.environment = std::move(environment);
  return run_child(command_line(program, args), options).status;
}

}  // namespace game::testing
