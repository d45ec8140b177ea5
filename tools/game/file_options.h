#pragma once
// The files a command reads and writes, checked before its work starts rather than when its
// results are written: each output is a path write_file_atomically accepts (a regular file or
// a new path, util/atomic_file.h), and no output is one of the inputs or another output
// (util/file_identity.h).

#include <vector>

#include "util/file_identity.h"

namespace game::cli {

// Throws IoError (an output that is not a regular file, named with its option) or InputError
// (two options naming one file). Empty paths are options not given.
void check_file_options(const std::vector<NamedFile>& inputs, const std::vector<NamedFile>& outputs);

}  // namespace game::cli
