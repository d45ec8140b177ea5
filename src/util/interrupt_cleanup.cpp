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

// Every signal whose default action ends the process without a core dump: each of them would
// otherwise leave the temporaries and the lock behind.
struct Ending {
  int signal;
  const char* line;
};
constexpr Ending kEndings[] = {
    {SIGINT, "game: interrupted (SIGINT): finished outputs are kept"},
    {SIGTERM, "game: terminated (SIGTERM): finished outputs are kept"},
    {SIGHUP, "game: hung up (SIGHUP: the terminal closed): finished outputs are kept"},
    {SIGPIPE, nullptr},  // `game ... | head`: ending quietly, as by default, is what a pipeline expects
    {SIGXCPU, "game: stopped (SIGXCPU: the CPU time limit): finished outputs are kept"},
    {SIGXFSZ, "game: stopped (SIGXFSZ: the file size limit): finished outputs are kept"},
    {SIGUSR1, "game: stopped (SIGUSR1): finished outputs are kept"},
    {SIGUSR2, "game: stopped (SIGUSR2): finished outputs are kept"},
    {SIGALRM, "game: stopped (SIGALRM): finished outputs are kept"},
    {SIGVTALRM, "game: stopped (SIGVTALRM): finished outputs are kept"},
    {SIGPROF, "game: stopped (SIGPROF): finished outputs are kept"},
};

// Whether the command goes on from its finished outputs with --resume (the experiments).
std::atomic<bool> resumable{false};

void on_interrupt(int signal) {
  for (auto& slot : slots)
    if (const char* path = slot.load()) ::unlink(path);
  for (const Ending& ending : kEndings)
    if (ending.signal == signal && ending.line) {
      write_stderr(ending.line);
      write_stderr(resumable.load() ? "; run again with --resume to go on\n" : "\n");
    }
  ::_exit(128 + signal);
}

}  // namespace

void install_interrupt_cleanup() {
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  for (const Ending& ending : kEndings) {
    struct sigaction previous {};
    // A signal ignored when we started (nohup's SIGHUP, a shell's SIGPIPE) stays ignored.
    if (sigaction(ending.signal, nullptr, &previous) == 0 && previous.sa_handler == SIG_IGN) continue;
    sigaction(ending.signal, &action, nullptr);
  }
}

void say_resumable_on_interrupt() { resumable.store(true); }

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
