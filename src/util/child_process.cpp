#include "util/child_process.h"

#include <fcntl.h>
#include <limits.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <map>

#include <fmt/format.h>

#include "util/errors.h"

extern char** environ;

namespace game {

namespace {

// The parent's environment with `extra` set on top, as "NAME=value" strings.
std::vector<std::string> child_environment(const std::vector<std::pair<std::string, std::string>>& extra) {
  std::map<std::string, std::string> values;
  std::vector<std::string> order;
  for (char** entry = environ; entry && *entry; ++entry) {
    const std::string text(*entry);
    const std::size_t equals = text.find('=');
    const std::string name = text.substr(0, equals);
    if (values.emplace(name, equals == std::string::npos ? "" : text.substr(equals + 1)).second) order.push_back(name);
  }
  for (const auto& [name, value] : extra) {
    if (name.empty() || name.find('=') != std::string::npos || name.find('\0') != std::string::npos)
      throw IoError(fmt::format("child process: '{}' is not an environment variable's name", name));
    if (values.find(name) == values.end()) order.push_back(name);
    values[name] = value;
  }
  std::vector<std::string> out;
  for (const auto& name : order) out.push_back(name + "=" + values[name]);
  return out;
}

std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (auto& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

// posix_spawn's file actions, freed on every path out.
class FileActions {
 public:
  FileActions() { posix_spawn_file_actions_init(&actions_); }
  ~FileActions() { posix_spawn_file_actions_destroy(&actions_); }
  FileActions(const FileActions&) = delete;
  FileActions& operator=(const FileActions&) = delete;
  posix_spawn_file_actions_t* get() { return &actions_; }

 private:
  posix_spawn_file_actions_t actions_;
};

// Spawns argv with `options`' redirections; stdout goes to `stdout_fd` when it is >= 0.
pid_t spawn(const std::vector<std::string>& argv, const ChildOptions& options, int stdout_fd) {
  if (argv.empty() || argv[0].empty()) throw IoError("child process: no program to run");
  for (const auto& word : argv)
    if (word.find('\0') != std::string::npos) throw IoError(fmt::format("child process: an argument of {} holds a NUL byte", argv[0]));
  std::vector<std::string> words = argv, environment = child_environment(options.environment);
  std::vector<char*> arg_pointers = pointers(words), env_pointers = pointers(environment);
  FileActions actions;
  if (stdout_fd >= 0) {
    posix_spawn_file_actions_adddup2(actions.get(), stdout_fd, STDOUT_FILENO);
  } else if (!options.stdout_path.empty()) {
    posix_spawn_file_actions_addopen(actions.get(), STDOUT_FILENO, options.stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  }
  if (options.stderr_to_stdout) {
    posix_spawn_file_actions_adddup2(actions.get(), STDOUT_FILENO, STDERR_FILENO);
  } else if (!options.stderr_path.empty()) {
    posix_spawn_file_actions_addopen(actions.get(), STDERR_FILENO, options.stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  }
  pid_t pid = 0;
  const bool search_path = argv[0].find('/') == std::string::npos;
  const int spawned = search_path ? ::posix_spawnp(&pid, argv[0].c_str(), actions.get(), nullptr, arg_pointers.data(), env_pointers.data())
                                  : ::posix_spawn(&pid, argv[0].c_str(), actions.get(), nullptr, arg_pointers.data(), env_pointers.data());
  return spawned == 0 ? pid : -1;
}

}  // namespace

int start_child(const std::vector<std::string>& argv, const ChildOptions& options) { return spawn(argv, options, -1); }

ChildResult wait_child(int pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw IoError(fmt::format("child process: cannot wait for pid {} ({})", pid, std::strerror(errno)));
  ChildResult result;
  if (WIFSIGNALED(status)) {
    result.signaled = true;
    result.status = 128 + WTERMSIG(status);
  } else {
    result.status = WIFEXITED(status) ? WEXITSTATUS(status) : 127;
  }
  return result;
}

ChildResult run_child(const std::vector<std::string>& argv, const ChildOptions& options) {
  int pipe_fds[2] = {-1, -1};
  if (options.capture_stdout && ::pipe2(pipe_fds, O_CLOEXEC) != 0)
    throw IoError(fmt::format("child process: cannot make a pipe ({})", std::strerror(errno)));
  pid_t pid = -1;
  try {
    pid = spawn(argv, options, pipe_fds[1]);
  } catch (...) {
    for (int fd : pipe_fds)
      if (fd >= 0) ::close(fd);
    throw;
  }
  if (pipe_fds[1] >= 0) ::close(pipe_fds[1]);
  std::string out;
  if (pipe_fds[0] >= 0) {
    std::array<char, 65536> buffer;
    for (;;) {
      const ssize_t n = pid < 0 ? 0 : ::read(pipe_fds[0], buffer.data(), buffer.size());
      if (n > 0) {
        out.append(buffer.data(), static_cast<std::size_t>(n));
      } else if (n == 0 || errno != EINTR) {
        break;
      }
    }
    ::close(pipe_fds[0]);
  }
  if (pid < 0) return {127, "", false};  // as a shell says "command not found"
  ChildResult result = wait_child(pid);
  result.out = std::move(out);
  return result;
}

std::string executable_folder() {
  std::array<char, PATH_MAX> path{};
  const ssize_t length = ::readlink("/proc/self/exe", path.data(), path.size() - 1);
  if (length <= 0) return ".";
  const std::string exe(path.data(), static_cast<std::size_t>(length));
  return exe.substr(0, exe.find_last_of('/'));
}

}  // namespace game
