#include "util/file_identity.h"

#include <sys/stat.h>

#include <system_error>

#include <fmt/format.h>

#include "util/errors.h"

namespace game {

namespace fs = std::filesystem;

fs::path file_behind(const std::string& path) {
  constexpr int kMaxLinks = 40;  // as the kernel's ELOOP limit
  fs::path p(path);
  std::error_code error;
  for (int links = 0; fs::is_symlink(fs::symlink_status(p, error)); ++links) {
    if (links == kMaxLinks) throw IoError(fmt::format("{}: too many levels of symbolic links", path));
    const fs::path target = fs::read_symlink(p, error);
    if (error) throw IoError(fmt::format("{}: cannot read the symbolic link ({})", path, error.message()));
    p = target.is_absolute() ? target : p.parent_path() / target;
  }
  return p;
}

bool same_file(const std::string& a, const std::string& b) {
  struct stat sa {
  }, sb{};
  const bool a_exists = ::stat(a.c_str(), &sa) == 0, b_exists = ::stat(b.c_str(), &sb) == 0;
  if (a_exists && b_exists) return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  if (a_exists != b_exists) return false;
  // Neither exists yet: the same path once symlinks and "." / ".." are resolved.
  std::error_code error;
  const fs::path na = fs::weakly_canonical(fs::absolute(file_behind(a)), error);
  const fs::path nb = fs::weakly_canonical(fs::absolute(file_behind(b)), error);
  return na.lexically_normal() == nb.lexically_normal();
}

void refuse_clashing_files(const std::vector<NamedFile>& inputs, const std::vector<NamedFile>& outputs) {
  for (std::size_t o = 0; o < outputs.size(); ++o) {
    const NamedFile& out = outputs[o];
    if (out.path.empty()) continue;
    for (const NamedFile& in : inputs)
      if (!in.path.empty() && same_file(in.path, out.path))
        throw InputError(fmt::format("{} and {} name the same file ({}): the output would overwrite the input; give {} another path", out.option,
                                     in.option, out.path, out.option));
    for (std::size_t p = o + 1; p < outputs.size(); ++p)
      if (!outputs[p].path.empty() && same_file(outputs[p].path, out.path))
        throw InputError(fmt::format("{} and {} name the same file ({}); give each output its own path", out.option, outputs[p].option, out.path));
  }
}

}  // namespace game
