#include "experiments/runner/run_lock.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cctype>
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

// Field `k` (from 3, the state) of /proc/PID/stat, or "" when the process does not exist.
std::string stat_field(long pid, int k) {
  std::string stat;
  try {
    stat = read_file(fmt::format("/proc/{}/stat", pid));
  } catch (const IoError&) {
    return "";
  }
  // The command name (field 2) is in parentheses and may hold spaces: count after its end.
  const std::size_t name_end = stat.rfind(')');
  if (name_end == std::string::npos) return "";
  std::istringstream fields(stat.substr(name_end + 1));
  std::string field;
  for (int i = 3; i <= k && (fields >> field); ++i)
    if (i == k) return field;
  return "";
}

// The start time of process `pid` in clock ticks after boot (field 22), or "" when it does not run.
std::string process_start(long pid) { return stat_field(pid, 22); }

std::string boot_id() {
  try {
    std::string id = read_file("/proc/sys/kernel/random/boot_id");
    while (!id.empty() && std::isspace(static_cast<unsigned char>(id.back()))) id.pop_back();
    return id.empty() ? "unknown-boot" : id;
  } catch (const IoError&) {
    return "unknown-boot";
  }
}

// Whether `pid` runs one of our binaries (an older lock names no start time to compare).
bool runs_game(long pid) {
  try {
    std::string name = read_file(fmt::format("/proc/{}/comm", pid));
    while (!name.empty() && std::isspace(static_cast<unsigned char>(name.back()))) name.pop_back();
    return name == "game" || name == "game-torch";
  } catch (const IoError&) {
    return false;
  }
}

std::string lock_content() { return RunFolderLock::content_for(::getpid()); }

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

// Whether `pid` runs: it exists and is not a zombie (a killed run its parent has not reaped yet,
// which kill(pid, 0) still finds, held the folder until it was).
bool process_alive(long pid) {
  if (!(::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM)) return false;
  const std::string state = stat_field(pid, 3);
  return state != "Z" && state != "X";
}

// The lock file's content, or "" once it is gone.
std::string content_of(const fs::path& file) {
  try {
    return read_file(file.string());
  } catch (const IoError&) {
    return "";
  }
}

}  // namespace

std::string RunFolderLock::content_for(long pid) { return fmt::format("{} {} {} {}\n", pid, host_name(), process_start(pid), boot_id()); }

RunFolderLock::RunFolderLock(const fs::path& folder) : file_(folder / kFileName) {
  std::error_code error;
  if (fs::exists(folder, error) && !fs::is_directory(folder, error))
    throw InputError(fmt::format("{}: is a file, not a folder; --out names the run's folder", folder.string()));
  if (folder.empty()) throw InputError("the run's folder is an empty path; --out names it");
  create_folder(folder.string());
  // Two tries: the second after taking a stale lock away.
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (try_create(file_)) {
      interrupt_slot_ = remove_on_interrupt(file_.c_str());  // Ctrl-C leaves no lock behind
      return;
    }
    std::error_code status_error;
    const fs::file_status what = fs::symlink_status(file_, status_error);
    if (!status_error && what.type() != fs::file_type::regular && what.type() != fs::file_type::not_found)
      throw InputError(fmt::format("{}: is not a lock file (a {}); remove it", file_.string(),
                                   what.type() == fs::file_type::directory ? "folder" : what.type() == fs::file_type::symlink ? "symlink" : "special file"));
    const std::string content = content_of(file_);
    if (content.empty()) continue;  // removed between our try and the read (its owner ended), or just being written
    std::istringstream fields(content);
    long pid = 0;
    std::string host, start, boot;
    const std::string remedy = fmt::format("remove {} if no run is going on there", file_.string());
    if (!(fields >> pid >> host) || pid <= 0 || content.size() > 512)
      throw InputError(fmt::format("{}: locked by a lock file that is not 'PID HOST START BOOT' ('{}'); {}", folder.string(),
                                   content.substr(0, 120), remedy));
    const bool with_start = static_cast<bool>(fields >> start >> boot);
    if (host != host_name())
      throw InputError(
          fmt::format("{}: another game run holds it (pid {} on host {}); wait for it to end, or {}", folder.string(), pid, host, remedy));
    // The very process that wrote the lock: alive, and started when the lock says, in this boot.
    const bool held = process_alive(pid) && (with_start ? boot == boot_id() && !start.empty() && process_start(pid) == start : runs_game(pid));
    if (held)
      throw InputError(fmt::format("{}: another game run holds it (pid {}); wait for it to end, or stop it first", folder.string(), pid));
    // Stale. Removed only if unchanged since we read it, so a lock another process has just
    // taken over is not removed in its place.
    if (content_of(file_) == content) {
      ::unlink(file_.c_str());
      std::fprintf(stderr, "game: note: %s: taking over the lock of pid %ld, which is no longer running (or is another process now)\n",
                   folder.string().c_str(), pid);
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
