#pragma once
// The project's error types. Every user-facing failure is one of these, with a message that
// names the file, field and value at fault; the CLI prints it on one line and exits with 2.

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

}  // namespace game
