#include "util/fault_injection.h"

#include <atomic>
#include <cstdlib>

namespace game {

namespace {

long from_environment(const char* name) {
  const char* value = std::getenv(name);
  return value ? std::strtol(value, nullptr, 10) : 0;
}

}  // namespace

WriteFault next_write_fault() {
  static const long kill_at = from_environment("GAME_FAULT_KILL_AT_WRITE");
  static const long full_disk_at = from_environment("GAME_FAULT_FULL_DISK_AT_WRITE");
  static std::atomic<long> writes{0};
  const long n = ++writes;
  if (n == kill_at) return WriteFault::kill;
  if (n == full_disk_at) return WriteFault::full_disk;
  return WriteFault::none;
}

}  // namespace game
