#include "util/zip_structure.h"

#include <cstdint>
#include <cstring>

#include <fmt/format.h>

#include "util/errors.h"

namespace game {

namespace {

constexpr std::uint32_t kEndOfDirectory = 0x06054b50, kZip64EndOfDirectory = 0x06064b50, kZip64Locator = 0x07064b50;
constexpr std::uint32_t kDirectoryEntry = 0x02014b50, kLocalHeader = 0x04034b50;
constexpr std::size_t kEndSize = 22, kZip64EndSize = 56, kLocatorSize = 20, kEntrySize = 46, kLocalSize = 30;

// Little-endian fields at checked offsets of the archive.
class Archive {
 public:
  Archive(const std::string& bytes, const std::string& path, const char* kind) : bytes_(bytes), path_(path), kind_(kind) {}
  std::size_t size() const { return bytes_.size(); }
  template <typename T>
  T at(std::uint64_t offset) const {
    need(offset, sizeof(T));
    T value;
    std::memcpy(&value, bytes_.data() + offset, sizeof(T));
    return value;
  }
  void need(std::uint64_t offset, std::uint64_t length) const {
    if (offset > bytes_.size() || length > bytes_.size() - offset) fail(fmt::format("a record at byte {} runs past the end", offset));
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw IoError(fmt::format("{}: not a well-formed {} ({}; truncated or edited?)", path_, kind_, what));
  }

 private:
  const std::string& bytes_;
  const std::string& path_;
  const char* kind_;
};

struct Directory {
  std::uint64_t entries = 0, offset = 0, size = 0, end = 0;  // end: where the directory must stop
};

Directory find_directory(const Archive& zip) {
  if (zip.size() < kEndSize) zip.fail("shorter than a zip end record");
  // The end record is the last 22 bytes plus a comment of at most 64 KiB.
  std::uint64_t end = zip.size() - kEndSize;
  const std::uint64_t lowest = zip.size() > kEndSize + 0xFFFF ? zip.size() - kEndSize - 0xFFFF : 0;
  while (!(zip.at<std::uint32_t>(end) == kEndOfDirectory && end + kEndSize + zip.at<std::uint16_t>(end + 20) == zip.size())) {
    if (end == lowest) zip.fail("no zip end record");
    --end;
  }
  if (zip.at<std::uint16_t>(end + 4) != 0 || zip.at<std::uint16_t>(end + 6) != 0) zip.fail("a multi-disk archive");
  Directory d{zip.at<std::uint16_t>(end + 10), zip.at<std::uint32_t>(end + 16), zip.at<std::uint32_t>(end + 12), end};
  if (end >= kLocatorSize && zip.at<std::uint32_t>(end - kLocatorSize) == kZip64Locator) {
    const auto zip64 = zip.at<std::uint64_t>(end - kLocatorSize + 8);
    if (zip64 > end - kLocatorSize || end - kLocatorSize - zip64 < kZip64EndSize || zip.at<std::uint32_t>(zip64) != kZip64EndOfDirectory)
      zip.fail("a zip64 locator that points at no zip64 end record");
    d = {zip.at<std::uint64_t>(zip64 + 32), zip.at<std::uint64_t>(zip64 + 48), zip.at<std::uint64_t>(zip64 + 40), zip64};
  }
  if (d.offset > d.end || d.size > d.end - d.offset) zip.fail("a central directory outside the file");
  if (d.entries > d.size / kEntrySize) zip.fail("more entries than the central directory holds");
  return d;
}

ZipEntry check_entry(const Archive& zip, const std::string& bytes, std::uint64_t entry, const Directory& d, std::uint64_t& next) {
  if (zip.at<std::uint32_t>(entry) != kDirectoryEntry) zip.fail(fmt::format("no directory entry at byte {}", entry));
  const auto flags = zip.at<std::uint16_t>(entry + 8);
  const auto method = zip.at<std::uint16_t>(entry + 10);
  const auto stored = zip.at<std::uint32_t>(entry + 20), uncompressed = zip.at<std::uint32_t>(entry + 24);
  const auto name = zip.at<std::uint16_t>(entry + 28), extra = zip.at<std::uint16_t>(entry + 30), comment = zip.at<std::uint16_t>(entry + 32);
  const std::uint64_t local = zip.at<std::uint32_t>(entry + 42);
  next = entry + kEntrySize + name + extra + comment;
  if (next > d.offset + d.size) zip.fail(fmt::format("the directory entry at byte {} runs past the directory", entry));
  if (flags & 1) zip.fail("an encrypted entry");
  if (stored == 0xFFFFFFFF || local == 0xFFFFFFFF) zip.fail("an entry of 4 GB or more");
  if (local > d.offset || d.offset - local < kLocalSize || zip.at<std::uint32_t>(local) != kLocalHeader)
    zip.fail(fmt::format("the entry at byte {} points at no local header", entry));
  const std::uint64_t data = local + kLocalSize + zip.at<std::uint16_t>(local + 26) + zip.at<std::uint16_t>(local + 28);
  if (data > d.offset || stored > d.offset - data) zip.fail(fmt::format("the data of the entry at byte {} runs into the directory", entry));
  return {bytes.substr(entry + kEntrySize, name), method, data, stored, uncompressed};
}

}  // namespace

std::vector<ZipEntry> check_zip_structure(const std::string& bytes, const std::string& path, const char* kind) {
  const Archive zip(bytes, path, kind);
  const Directory d = find_directory(zip);
  std::vector<ZipEntry> entries;
  std::uint64_t entry = d.offset;
  for (std::uint64_t i = 0; i < d.entries; ++i) entries.push_back(check_entry(zip, bytes, entry, d, entry));
  return entries;
}

}  // namespace game
