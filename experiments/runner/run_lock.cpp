#include "experiments/runner/run_lock.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/interrupt_cleanup.h"

namespace game {

namespace fs = std::filesystem;

namespace {

std::string host_name() {
  char name[256] = {};
  if (::gethostname(name, sizeof(name) - 1) != 0) return "unknown-host";
  return name;
}

std::string lock_content() { return fmt::format("{} {}\n", ::getpid(), host_name()); }

// Creates the lock file with our pid and host; false when it exists already.
bool try_create(const fs::path& file) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    if (errno == EEXIST) return false;
    throw IoError(fmt::format("{}: cannot create the run folder's lock ({})", file.string(), std::strerror(errno)));
  }
  const std::string content = lock_content();
  const bool written = ::write(fd, content.data(), content.size()) == static_cast<ssize_t>(content.size());
  ::close(fd);
  if (!written) {
    ::unlink(file.c_str());
    throw IoError(fmt::format("{}: cannot write the run folder's lock", file.string()));
  }
  return true;
}

bool process_alive(long pid) { return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM; }

// The lock file's content, or "" once it is gone.
std::string content_of(const fs::path& file) {
  try {
    return read_file(file.string());
  } catch (const IoError&) {
    return "";
  }
}

}  // namespace

RunFolderLock::RunFolderLock(const fs::path& folder) : file_(folder / kFileName) {
  std::error_code error;
  if (fs::exists(folder, error) && !fs::is_directory(folder, error))
    throw InputError(fmt::format("{}: is a file, not a folder; --out names the run's folder", folder.string()));
  fs::create_directories(folder);
  // Two tries: the second after taking a stale lock away.
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (try_create(file_)) {
      interrupt_slot_ = remove_on_interrupt(file_.c_str());  // Ctrl-C leaves no lock behind
      return;
    }
    const std::string content = content_of(file_);
    if (content.empty()) continue;  // removed between our try and the read (its owner ended), or just being written
    std::istringstream fields(content);
    long pid = 0;
    std::string host;
    const std::string remedy = fmt::format("remove {} if no run is going on there", file_.string());
    if (!(fields >> pid >> host) || pid <= 0)
      throw InputError(fmt::format("{}: locked by a lock file that is not 'PID HOST' ('{}'); {}", folder.string(), content, remedy));
    if (host != host_name())
      throw InputError(
          fmt::format("{}: another game run holds it (pid {} on host {}); wait for it to end, or {}", folder.string(), pid, host, remedy));
    if (process_alive(pid))
      throw InputError(fmt::format("{}: another game run holds it (pid {}); wait for it to end, or stop it first", folder.string(), pid));
    // Stale. Removed only if unchanged since we read it, so a lock another process has just
    // taken over is not removed in its place.
    if (content_of(file_) == content) {
      ::unlink(file_.c_str());
      std::fprintf(stderr, "game: note: %s: taking over the lock of pid %ld, which is no longer running\n", folder.string().c_str(), pid);
      std::fflush(stderr);
    }
  }
  throw InputError(fmt::format("{}: another game run took its lock just now ({})", folder.string(), file_.string()));
}

RunFolderLock::~RunFolderLock() {
  release_interrupt_slot(interrupt_slot_);
  if (content_of(file_) == lock_content()) ::unlink(file_.c_str());  // ours still (not removed by hand and taken by another run)
}

}  // namespace game
