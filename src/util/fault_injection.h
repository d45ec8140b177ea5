#pragma once
// Faults the fault tests inject into the outputs a command writes (tests/experiment_test.cpp,
// tests/cli_test.cpp), through the environment, read once per process:
//   GAME_FAULT_KILL_AT_WRITE=N        the process SIGKILLs itself when its Nth output (from 1),
//                                     complete in its temporary file, is about to be renamed
//                                     into place: a kill at the worst moment, deterministically;
//   GAME_FAULT_FULL_DISK_AT_WRITE=N   the Nth output's write fails as on a full disk (ENOSPC).
// Without them (everywhere outside those tests) an output pays one atomic increment.

namespace game {

enum class WriteFault { none, full_disk, kill };

// Counts one output and says which fault, if any, it gets.
WriteFault next_write_fault();

}  // namespace game
