#include "util/atomic_file.h"

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ext/stdio_filebuf.h>  // an ostream on the temporary's descriptor
#include <filesystem>
#include <ostream>
#include <random>
#include <regex>
#include <sstream>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

#include "util/errors.h"
#include "util/fault_injection.h"
#include "util/file_identity.h"
#include "util/interrupt_cleanup.h"
#include "util/memory_budget.h"

namespace game {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kMaxFileNameBytes = 255;  // NAME_MAX of Linux file systems

std::string temporary_name_for(const std::string& path) {
  // The pid and a random suffix keep concurrent writers (parallel trials) apart.
  std::random_device device;
  std::ostringstream suffix;
  suffix << ".tmp." << ::getpid() << "." << std::hex << device();
  // A name near the file system's limit (255 bytes) keeps its suffix by giving up the end of
  // its base name: the temporary must be creatable wherever the output is.
  const std::size_t slash = path.find_last_of('/');
  const std::size_t base = slash == std::string::npos ? 0 : slash + 1;
  std::string name = path;
  if (path.size() - base + suffix.str().size() > kMaxFileNameBytes) name.resize(base + kMaxFileNameBytes - suffix.str().size());
  return name + suffix.str();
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

// The file `path` names, through symlinks: refuses what is not a regular file or a new path in
// an existing folder (a link to a FIFO, a folder or into no folder too: the user meant what it
// names, which a write would not reach), and a name longer than a file system takes.
std::string output_target(const std::string& path) {
  if (fs::path(path).filename().string().size() > kMaxFileNameBytes)
    throw IoError(fmt::format("{}...: a file name of {} bytes, more than the {} a file system takes", path.substr(0, 80),
                              fs::path(path).filename().string().size(), kMaxFileNameBytes));
  const fs::path target = file_behind(path);
  std::error_code error;
  // The folder must be there (else the command would fail only when it writes, after its work).
  const fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  if (!fs::is_directory(folder, error))
    throw IoError(fmt::format("{}: its folder {} does not exist (or is not a folder)", path, folder.string()));
  const fs::file_type type = fs::status(target, error).type();
  if (type != fs::file_type::regular && type != fs::file_type::not_found && type != fs::file_type::none) {
    const std::string through = target.string() == path ? "" : " (through the symlink to " + target.string() + ")";
    throw IoError(path + ": is " + kind_of(type) + through + ", not a regular file; an output must be a regular file or a new path");
  }
  return target.string();
}

}  // namespace

void check_output_file(const std::string& path) { output_target(path); }

bool is_temporary_file_name(const std::string& name) {
  static const std::regex pattern(R"(.+\.tmp\.[0-9]+\.[0-9a-f]+)");
  return std::regex_match(name, pattern);
}

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write, bool binary) {
  output_target(path);  // refuses what is not a regular file or a new path, through symlinks
  // The temporary goes beside the name and is renamed onto it: a symlink there is replaced,
  // never written through (a link planted in a shared run folder, report.md -> ~/.bashrc,
  // must not let a write land on its target).
  const std::string temporary = temporary_name_for(path);
  const int cleanup = remove_on_interrupt(temporary.c_str());
  const WriteFault fault = next_write_fault();
  try {
    // Made new (O_EXCL) and never through a link (O_NOFOLLOW): something planted at the
    // temporary's name is refused, not written through.
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd < 0) throw IoError(path + ": cannot open for writing: " + std::strerror(errno));
    __gnu_cxx::stdio_filebuf<char> file(fd, std::ios::out | (binary ? std::ios::binary : std::ios::openmode{}));
    std::ostream out(&file);
    write(out);
    out.flush();
    if (fault == WriteFault::full_disk) {
      errno = ENOSPC;
      out.setstate(std::ios::badbit);
    }
    if (!out || file.close() == nullptr) throw IoError(path + ": write failed: " + std::strerror(errno));
    if (fault == WriteFault::kill) ::kill(::getpid(), SIGKILL);
    if (std::rename(temporary.c_str(), path.c_str()) != 0) throw IoError(path + ": cannot rename the temporary file into place: " + std::strerror(errno));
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

void create_folder(const std::string& folder) {
  if (folder.empty()) throw IoError("an empty path names no folder");
  std::error_code error;
  fs::create_directories(folder, error);
  if (error) throw IoError(fmt::format("{}: cannot make this folder ({})", folder, error.message()));
  if (!fs::is_directory(folder, error)) throw IoError(fmt::format("{}: cannot make this folder (a file is in the way)", folder));
}

std::string read_file(const std::string& path) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer before it can be refused.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    if (errno == ENOENT) throw IoError(path + ": cannot open for reading (missing file?)");
    throw IoError(path + ": cannot open for reading: " + std::strerror(errno));
  }
  struct FdCloser {
    int fd;
    ~FdCloser() { ::close(fd); }
  } closer{fd};
  struct stat info {};
  if (::fstat(fd, &info) != 0) throw IoError(path + ": cannot read: " + std::strerror(errno));
  // The file that was opened is the one checked (fstat, not a second lookup of the path).
  if (!S_ISREG(info.st_mode)) {
    const fs::file_type type = S_ISDIR(info.st_mode) ? fs::file_type::directory : S_ISCHR(info.st_mode) ? fs::file_type::character
                               : S_ISBLK(info.st_mode) ? fs::file_type::block : S_ISFIFO(info.st_mode) ? fs::file_type::fifo
                               : S_ISSOCK(info.st_mode) ? fs::file_type::socket : fs::file_type::unknown;
    throw IoError(path + ": is " + kind_of(type) + ", not a regular file; an input must be a regular file");
  }
  const auto size = static_cast<std::uint64_t>(info.st_size);
  refuse_beyond_memory(static_cast<long double>(size), path, "the file's size", "is it the file you meant?");
  // Read to the end, not to st_size: files of /proc say 0 and hold text.
  std::string content;
  content.reserve(static_cast<std::size_t>(size));
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof(buffer));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw IoError(path + ": read failed: " + std::strerror(errno));
    if (n == 0) break;
    content.append(buffer, static_cast<std::size_t>(n));
    if (content.size() > size + sizeof(buffer))  // growing while read: bounded like its size
      refuse_beyond_memory(static_cast<long double>(content.size()), path, "what was read of it", "is it the file you meant?");
  }
  return content;
}

}  // namespace game
