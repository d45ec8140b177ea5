#pragma once
// What every fuzz target shares (tests/fuzz/README.md): the libFuzzer entry point each one
// defines, and the rule a reader must keep on any input: it returns, or throws one of the
// project's errors (util/errors.h: InputError, IoError), whose message the CLI prints on one
// line. Anything else (another exception, a crash, a sanitizer report, a hang, memory past
// libFuzzer's -rss_limit_mb) is a finding.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <functional>
#include <string>
#include <typeinfo>

#include "util/errors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace game::fuzz {

// Runs `read`; a project error is the reader's refusal, anything else aborts with its type.
inline void expect_only_project_errors(const char* target, const std::function<void()>& read) {
  try {
    read();
  } catch (const InputError&) {
  } catch (const IoError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: a reader threw %s, not a project error: %s\n", target, typeid(e).name(), e.what());
    std::abort();
  }
}

// A scratch file of this process for readers that take a path, rewritten per input: in $TMPDIR
// (else /tmp), and removed when the process exits (a fuzz run or a replay leaves nothing behind;
// a crash leaves it, beside the crash's own input).
inline const std::string& scratch_path() {
  struct ScratchFile {
    std::string path;
    ~ScratchFile() { std::remove(path.c_str()); }
  };
  static const ScratchFile file{[] {
    const char* folder = std::getenv("TMPDIR");
    return std::string(folder != nullptr && *folder != '\0' ? folder : "/tmp") + "/game-fuzz-" + std::to_string(::getpid()) + ".bin";
  }()};
  return file.path;
}

inline const std::string& write_scratch(const std::string& bytes) {
  std::ofstream(scratch_path(), std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return scratch_path();
}

}  // namespace game::fuzz
