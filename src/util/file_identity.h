#pragma once
// Which file a path names, so that a command can refuse to write an output over one of its
// inputs (or two outputs into one file) before it does any work: existing files are compared
// by device and inode (hard links and symlinks included), new paths by their normalised form.

#include <filesystem>
#include <string>
#include <vector>

namespace game {

// The path a write to `path` lands on: a symlink (or a chain of them) followed to its target,
// which need not exist yet; any other path unchanged. Throws IoError for a symlink loop.
std::filesystem::path file_behind(const std::string& path);

// Whether `a` and `b` name one file (or folder), existing or not.
bool same_file(const std::string& a, const std::string& b);

// A file a command reads or writes, with the option that gave it (for the message).
struct NamedFile {
  std::string option;  // e.g. "--out", or a description such as "the report (--out's .report.json)"
  std::string path;    // empty: the option was not given, skipped
};

// Throws InputError naming both options and the path when an output is the same file as an
// input, or as another output. Inputs may share a file with each other.
void refuse_clashing_files(const std::vector<NamedFile>& inputs, const std::vector<NamedFile>& outputs);

}  // namespace game
