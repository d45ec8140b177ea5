#include "data/pickle_scan.h"

#include <cstdint>
#include <cstring>

#include <fmt/format.h>

#include "util/errors.h"

namespace game {

namespace {

class PickleScan {
 public:
  PickleScan(std::string_view pickle, const std::string& path) : pickle_(pickle), path_(path) {}

  void run() {
    while (true) {
      const std::size_t at = at_;
      const auto opcode = static_cast<unsigned char>(byte());
      if (opcode == '.') return;  // STOP
      argument(opcode, at);
    }
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw IoError(fmt::format("{}: not a dataset's pickle ({})", path_, what)); }

  char byte() {
    if (at_ >= pickle_.size()) fail("it ends before its STOP");
    return pickle_[at_++];
  }
  std::uint64_t little(int bytes) {
    if (pickle_.size() - at_ < static_cast<std::size_t>(bytes)) fail(fmt::format("a field at byte {} runs past its end", at_));
    std::uint64_t value = 0;
    for (int k = 0; k < bytes; ++k) value |= static_cast<std::uint64_t>(static_cast<unsigned char>(pickle_[at_ + k])) << (8 * k);
    at_ += static_cast<std::size_t>(bytes);
    return value;
  }
  // `length` bytes of data, declared at byte `at`: inside the pickle, or refused.
  std::string_view take(std::uint64_t length, std::size_t at) {
    if (length > pickle_.size() - at_) fail(fmt::format("byte {} declares {} bytes, more than the {} left", at, length, pickle_.size() - at_));
    const std::string_view data = pickle_.substr(at_, static_cast<std::size_t>(length));
    at_ += static_cast<std::size_t>(length);
    return data;
  }
  std::string_view line() {
    const std::size_t end = pickle_.find('\n', at_);
    if (end == std::string_view::npos) fail(fmt::format("a text argument at byte {} has no end", at_));
    const std::string_view text = pickle_.substr(at_, end - at_);
    at_ = end + 1;
    return text;
  }
  void global(std::string_view module, std::string_view name) const {
    const bool storage = module == "torch" && name.size() > 7 && name.substr(name.size() - 7) == "Storage";
    if (storage || (module == "torch._utils" && name == "_rebuild_tensor_v2") || (module == "collections" && name == "OrderedDict") ||
        (module == "torch.jit._pickle" && name == "restore_type_tag"))
      return;
    fail(fmt::format("it names {}.{}, which no file of tensors and strings holds", module, name));
  }

  void argument(unsigned char opcode, std::size_t at) {
    switch (opcode) {
      // No argument.
      case '(': case '0': case '1': case '2': case 'N': case 'Q': case 'R': case 'a': case 'b': case 'd': case '}': case 'e':
      case 'l': case ']': case 'o': case 's': case 't': case ')': case 'u': case 0x81: case 0x85: case 0x86: case 0x87: case 0x88:
      case 0x89: case 0x8f: case 0x90: case 0x91: case 0x92: case 0x94:
        return;
      case 0x80: little(1); return;                                         // PROTO
      case 'K': case 'h': case 'q': little(1); return;                      // BININT1, BINGET, BINPUT
      case 'M': little(2); return;                                          // BININT2
      case 'J': case 'j': case 'r': little(4); return;                      // BININT, LONG_BINGET, LONG_BINPUT
      case 'G': little(8); return;                                          // BINFLOAT
      case 0x95: little(8); return;                                         // FRAME (its length is a hint)
      case 'F': case 'I': case 'L': case 'S': case 'V': case 'g': case 'p': line(); return;  // text forms of values and memo keys
      case 'c': {  // GLOBAL module\nname\n
        const std::string_view module = line(), name = line();
        global(module, name);
        return;
      }
      case 'U': case 'C': case 0x8a: case 0x8c: take(little(1), at); return;  // SHORT_BINSTRING, SHORT_BINBYTES, LONG1, SHORT_BINUNICODE
      case 'T': case 'X': case 'B': case 0x8b: take(little(4), at); return;    // BINSTRING, BINUNICODE, BINBYTES, LONG4
      case 0x8d: case 0x8e: take(little(8), at); return;                      // BINUNICODE8, BINBYTES8
      default:
        fail(fmt::format("opcode 0x{:02x} at byte {} is not one a dataset's pickle holds", opcode, at));
    }
  }

  std::string_view pickle_;
  const std::string& path_;
  std::size_t at_ = 0;
};

}  // namespace

void check_data_pickle(std::string_view pickle, const std::string& path) { PickleScan(pickle, path).run(); }

}  // namespace game
