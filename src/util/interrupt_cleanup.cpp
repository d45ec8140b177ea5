#include "util/interrupt_cleanup.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstring>

namespace game {

namespace {

constexpr int kSlots = 256;  // more outputs in flight at once than any command writes
std::atomic<const char*> slots[kSlots];

void write_stderr(const char* text) {
  const ssize_t ignored = ::write(STDERR_FILENO, text, std::strlen(text));
  (void)ignored;
}

void on_interrupt(int signal) {
  for (auto& slot : slots)
    if (const char* path = slot.load()) ::unlink(path);
  write_stderr(signal == SIGINT ? "game: interrupted (SIGINT): finished outputs are kept; run again with --resume to go on\n"
                                : "game: terminated (SIGTERM): finished outputs are kept; run again with --resume to go on\n");
  ::_exit(128 + signal);
}

}  // namespace

void install_interrupt_cleanup() {
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int remove_on_interrupt(const char* path) {
  for (int i = 0; i < kSlots; ++i) {
    const char* empty = nullptr;
    if (slots[i].compare_exchange_strong(empty, path)) return i;
  }
  return -1;
}

void release_interrupt_slot(int slot) {
  if (slot >= 0) slots[slot].store(nullptr);
}

}  // namespace game
