#pragma once
// The project's error types. Every user-facing failure is one of these, with a message that
// names the file, field and value at fault; the CLI prints it on one line and exits with 2.
// A ProgrammingError is a broken invariant of our own code, not the user's fault: the CLI
// reports it as an internal error and exits with 70 (EX_SOFTWARE).

#include <stdexcept>
#include <string>

namespace game {

// Bad input from the user: an unknown name, a value out of range, a malformed option.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A file that cannot be read or written, or whose content is not what its loader expects.
struct IoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// An invariant of the code itself does not hold (a bug to report, not bad input).
struct ProgrammingError : std::logic_error {
  using std::logic_error::logic_error;
};

}  // namespace game
