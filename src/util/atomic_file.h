#pragma once
// Writing files so that a crash or an error never leaves a half-written result behind: the
// content goes to a temporary name in the same folder and is renamed over the target only
// once it is complete and flushed (rename is atomic within one filesystem).
//
// An output is a regular file or a new path. A device, FIFO, socket or folder named as an
// output is refused (a rename would replace it with a regular file), through symlinks too. A
// symlink is never written through: the temporary goes beside the link and is renamed onto
// it, so the link is replaced by the new file and its target is left as it was (a link
// planted in a shared run folder cannot make a write land on another file).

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

// Throws IoError naming `path` and what it is when write_file_atomically would refuse it (an
// existing output that is not a regular file, through symlinks): for commands that know their
// outputs up front, to refuse them before the work rather than after it.
void check_output_file(const std::string& path);

// Whether a file name is one of write_file_atomically's temporaries ("NAME.tmp.PID.HEX"),
// left behind only by a process killed while writing.
bool is_temporary_file_name(const std::string& name);

// Creates `folder` and its parents where missing; throws IoError "FOLDER: cannot make this
// folder (WHY)" (a file in the way, no permission, a symlink loop) instead of the standard
// library's filesystem_error.
void create_folder(const std::string& folder);

// Reads a whole file; throws IoError naming the file if it is not a regular file (a folder, a
// FIFO, a device such as /dev/zero: refused before anything is read or waited for), is larger
// than the machine's memory, cannot be opened or the read fails.
std::string read_file(const std::string& path);

}  // namespace game
