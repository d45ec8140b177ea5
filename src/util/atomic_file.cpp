#include "util/atomic_file.h"

#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

#include <unistd.h>

#include "util/errors.h"

namespace game {

namespace {

std::string temporary_name_for(const std::string& path) {
  // The pid and a random suffix keep concurrent writers (parallel trials) apart.
  std::random_device device;
  std::ostringstream name;
  name << path << ".tmp." << ::getpid() << "." << std::hex << device();
  return name.str();
}

}  // namespace

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write, bool binary) {
  const std::string temporary = temporary_name_for(path);
  try {
    std::ofstream out(temporary, binary ? std::ios::binary | std::ios::trunc : std::ios::trunc);
    if (!out) throw IoError(path + ": cannot open for writing");
    write(out);
    out.flush();
    if (!out) throw IoError(path + ": write failed");
    out.close();
    if (std::rename(temporary.c_str(), path.c_str()) != 0) throw IoError(path + ": cannot rename the temporary file into place");
  } catch (...) {
    std::remove(temporary.c_str());
    throw;
  }
}

void write_file_atomically(const std::string& path, const std::string& content, bool binary) {
  write_file_atomically(
      path, [&](std::ostream& out) { out.write(content.data(), static_cast<std::streamsize>(content.size())); }, binary);
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path + ": cannot open for reading (missing file?)");
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad()) throw IoError(path + ": read failed");
  return content.str();
}

}  // namespace game
