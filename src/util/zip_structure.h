#pragma once
// The container of torch.save / TorchScript files (datasets, models bundles) is a zip archive.
// LibTorch 1.13's zip reader (miniz) reads past its buffer on some malformed archives (a
// heap-buffer-overflow found by tests/fuzz/fuzz_dataset_file), so a file is checked here, in
// plain C++, before LibTorch sees it: the end-of-central-directory record (and the zip64 one
// LibTorch always writes), the central directory inside the file, and every entry's local
// header and data inside the file before the directory.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace game {

// One entry of a checked archive: its name, and where its bytes lie in the archive.
struct ZipEntry {
  std::string name;
  std::uint16_t method = 0;  // 0: stored (what LibTorch writes); anything else: compressed
  std::uint64_t offset = 0, size = 0, uncompressed_size = 0;
};

// Throws IoError naming `path` and what is wrong when `bytes` is not a well-formed archive of
// the kind LibTorch (or numpy.savez) writes (no spanning, no encryption, entries under 4 GB);
// else its entries in directory order. `kind` names the archive in messages.
std::vector<ZipEntry> check_zip_structure(const std::string& bytes, const std::string& path, const char* kind = "torch archive");

// The bytes of a stored entry of `bytes` (checked by check_zip_structure).
inline std::string_view entry_bytes(const std::string& bytes, const ZipEntry& entry) {
  return std::string_view(bytes).substr(entry.offset, entry.size);
}

}  // namespace game
