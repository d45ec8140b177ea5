#pragma once
// Ctrl-C (SIGINT), SIGTERM and every other signal that ends a process by default without a
// core (SIGHUP, SIGPIPE, SIGXCPU, SIGXFSZ, SIGUSR1/2, SIGALRM, SIGVTALRM, SIGPROF) stop a
// command cleanly: the temporaries of the outputs being written and the run folder's lock are
// removed, one line says what happened and how to go on, and the process exits 128 + the
// signal's number (130 for SIGINT, 143 for SIGTERM). Whatever was renamed into place is
// complete (util/atomic_file.h), so `--resume` goes on from there.
//
// The handler may only make async-signal-safe calls: the paths to remove sit in a fixed table
// of slots, claimed and released around each write by the writer.

namespace game {

// Installs the handler for those signals (main() does, once); one ignored at start stays ignored.
void install_interrupt_cleanup();

// From now on the line a signal prints says to run again with --resume (for commands that can).
void say_resumable_on_interrupt();

// Marks `path` for removal if the process is interrupted, until the returned slot is released;
// `path` must stay alive until then. Returns -1 (no cleanup, still correct) when every slot is
// taken.
int remove_on_interrupt(const char* path);
void release_interrupt_slot(int slot);

}  // namespace game
