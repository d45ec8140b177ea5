#pragma once
// Writing files so that a crash or an error never leaves a half-written result behind: the
// content goes to a temporary name in the same folder and is renamed over the target only
// once it is complete and flushed (rename is atomic within one filesystem).

#include <functional>
#include <iosfwd>
#include <string>

namespace game {

// Calls `write` with a stream on a temporary file beside `path`, then renames it to `path`.
// If `write` throws or the stream fails, the temporary file is removed, `path` is untouched
// and the exception propagates (a stream failure becomes an IoError naming the file).
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write, bool binary = false);

// Same, for content already in memory.
void write_file_atomically(const std::string& path, const std::string& content, bool binary = false);

// Reads a whole file; throws IoError naming the file if it cannot be opened or read.
std::string read_file(const std::string& path);

}  // namespace game
