#include "util/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>

#include <signal.h>
#include <unistd.h>

#include "util/errors.h"
#include "util/fault_injection.h"
#include "util/file_identity.h"
#include "util/interrupt_cleanup.h"

namespace game {

namespace fs = std::filesystem;

namespace {

std::string temporary_name_for(const std::string& path) {
  // The pid and a random suffix keep concurrent writers (parallel trials) apart.
  std::random_device device;
  std::ostringstream name;
  name << path << ".tmp." << ::getpid() << "." << std::hex << device();
  return name.str();
}

const char* kind_of(fs::file_type type) {
  switch (type) {
    case fs::file_type::directory:
      return "a folder";
    case fs::file_type::character:
      return "a character device";
    case fs::file_type::block:
      return "a block device";
    case fs::file_type::fifo:
      return "a FIFO (named pipe)";
    case fs::file_type::socket:
      return "a socket";
    default:
      return "a special file";
  }
}

// The file the content lands on: `path`, or its symlink's target; refuses what is not a
// regular file or a new path.
std::string output_target(const std::string& path) {
  const fs::path target = file_behind(path);
  std::error_code error;
  const fs::file_type type = fs::status(target, error).type();
  if (type != fs::file_type::regular && type != fs::file_type::not_found && type != fs::file_type::none) {
    const std::string through = target.string() == path ? "" : " (through the symlink to " + target.string() + ")";
    throw IoError(path + ": is " + kind_of(type) + through + ", not a regular file; an output must be a regular file or a new path");
  }
  return target.string();
}

// An input stream on `path`; a folder (which std::ifstream opens on Linux, to read nothing)
// and a missing file are refused.
std::ifstream open_input(const std::string& path) {
  std::error_code error;
  if (fs::is_directory(path, error)) throw IoError(path + ": is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path + ": cannot open for reading (missing file?)");
  return in;
}

}  // namespace

void check_output_file(const std::string& path) { output_target(path); }

bool is_temporary_file_name(const std::string& name) {
  static const std::regex pattern(R"(.+\.tmp\.[0-9]+\.[0-9a-f]+)");
  return std::regex_match(name, pattern);
}

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write, bool binary) {
  const std::string target = output_target(path);
  const std::string temporary = temporary_name_for(target);
  const int cleanup = remove_on_interrupt(temporary.c_str());
  const WriteFault fault = next_write_fault();
  try {
    std::ofstream out(temporary, binary ? std::ios::binary | std::ios::trunc : std::ios::trunc);
    if (!out) throw IoError(path + ": cannot open for writing: " + std::strerror(errno));
    write(out);
    out.flush();
    if (fault == WriteFault::full_disk) {
      errno = ENOSPC;
      out.setstate(std::ios::badbit);
    }
    if (!out) throw IoError(path + ": write failed: " + std::strerror(errno));
    out.close();
    if (fault == WriteFault::kill) ::kill(::getpid(), SIGKILL);
    if (std::rename(temporary.c_str(), target.c_str()) != 0) throw IoError(path + ": cannot rename the temporary file into place: " + std::strerror(errno));
  } catch (...) {
    std::remove(temporary.c_str());
    release_interrupt_slot(cleanup);
    throw;
  }
  release_interrupt_slot(cleanup);
}

void write_file_atomically(const std::string& path, const std::string& content, bool binary) {
  write_file_atomically(
      path, [&](std::ostream& out) { out.write(content.data(), static_cast<std::streamsize>(content.size())); }, binary);
}

std::string read_file(const std::string& path) {
  std::ifstream in = open_input(path);
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad()) throw IoError(path + ": read failed");
  return content.str();
}

}  // namespace game
