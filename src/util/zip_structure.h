#pragma once
// The container of torch.save / TorchScript files (datasets, models bundles) is a zip archive.
// LibTorch 1.13's zip reader (miniz) reads past its buffer on some malformed archives (a
// heap-buffer-overflow found by tests/fuzz/fuzz_dataset_file), so a file is checked here, in
// plain C++, before LibTorch sees it: the end-of-central-directory record (and the zip64 one
// LibTorch always writes), the central directory inside the file, and every entry's local
// header and data inside the file before the directory.

#include <string>

namespace game {

// Throws IoError naming `path` and what is wrong when `bytes` is not a well-formed archive of
// the kind LibTorch writes (no spanning, no encryption, entries under 4 GB).
void check_zip_structure(const std::string& bytes, const std::string& path);

}  // namespace game
