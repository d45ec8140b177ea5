#pragma once
// One run at a time in a run folder. Two runs in one folder (a fresh run and a --resume, or a
// --force that empties the folder under a running experiment) would both do the whole work
// and overwrite each other's files, so the first takes FOLDER/run.lock and the second refuses.
//
// The lock file is created atomically (O_CREAT | O_EXCL) and holds "PID HOST START BOOT": the
// owner's pid and host, its start time (clock ticks after boot, /proc/PID/stat) and the boot's
// id; it is removed when the lock is destroyed, at a normal end or while an error unwinds. A
// run killed outright leaves it behind: a lock whose pid no longer runs on this host, or runs
// as another process than the one that wrote it (a reused pid, another boot: its start time
// differs), is stale and is taken over, with a note on stderr. A lock from another host cannot
// be checked and is refused like a live one. An older lock of "PID HOST" only is held while
// its pid is a running game binary. Ctrl-C and the other ending signals
// (util/interrupt_cleanup.h) remove it too.

#include <filesystem>

namespace game {

class RunFolderLock {
 public:
  static constexpr const char* kFileName = "run.lock";

  // Creates `folder` when missing and takes its lock; throws InputError naming the owner's pid
  // (and host) when a live run holds it.
  explicit RunFolderLock(const std::filesystem::path& folder);
  ~RunFolderLock();
  RunFolderLock(const RunFolderLock&) = delete;
  // What process `pid` of this host writes into a lock it takes: "PID HOST START BOOT\n"
  // (START empty when it does not run).
  static std::string content_for(long pid);
  RunFolderLock& operator=(const RunFolderLock&) = delete;

 private:
  std::filesystem::path file_;
  int interrupt_slot_ = -1;  // util/interrupt_cleanup.h
};

}  // namespace game
