// The fuzz targets' scratch file (tests/fuzz/fuzz_input.h): in $TMPDIR where it is set, and
// gone once the process exits (it was left in /tmp, one file per fuzz or replay run).

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "fuzz/fuzz_input.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

TEST(FuzzScratch, IsWrittenInTmpdirAndRemovedAtExit) {
  game::testing::ScratchDir dir;
  const pid_t child = ::fork();  // the scratch path is fixed once per process, as a fuzz run's is
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::setenv("TMPDIR", dir.path().c_str(), 1);
    const std::string& path = game::fuzz::write_scratch("some input");
    const bool in_tmpdir = fs::path(path).parent_path() == dir.path() && fs::file_size(path) == 10;
    std::exit(in_tmpdir ? 0 : 3);  // exit(), as libFuzzer and the replay end: static destructors run
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "the scratch file was not written in $TMPDIR";
  EXPECT_TRUE(fs::is_empty(dir.path())) << "the scratch file was left behind";
}

}  // namespace
