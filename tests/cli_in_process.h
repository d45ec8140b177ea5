#pragma once
// The `game` command line in-process, through run_cli(), for tests: a command as one string,
// its exit status, stdout and stderr, and the check of a failure (status 2 and exactly one
// line "game: error: ..." on stderr, as main() gives them).

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "command_words.h"
#include "game/cli.h"

namespace game::testing {

struct Ran {
  int status = -1;
  std::string out, err, error;
};

inline Ran game(const std::vector<std::string>& args) {
  Ran r;
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  r.status = game::cli::run_cli(args, &r.error);
  r.err = ::testing::internal::GetCapturedStderr();
  r.out = ::testing::internal::GetCapturedStdout();
  return r;
}

inline Ran game(const std::string& args) { return game(words(args)); }

// A failure: status 2 and exactly one line on stderr, "game: error: ..." mentioning `needle`.
inline void expect_error(const std::string& args, const std::string& needle) {
  const Ran r = game(args);
  EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << "\n" << r.err;
  EXPECT_EQ(r.err.rfind("game: error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << args << "\nstderr: " << r.err;
  EXPECT_EQ(r.err, r.error + "\n");
}

}  // namespace game::testing
