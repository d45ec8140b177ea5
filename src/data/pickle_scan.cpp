#include "data/pickle_scan.h"

#include <cstdint>
#include <vector>

#include <fmt/format.h>

#include "util/errors.h"

namespace game {

namespace {

// The opcodes LibTorch's unpickler reads (torch/csrc/jit/serialization/unpickler.cpp,
// readInstruction), each with what it takes from the stack and leaves on it. LibTorch checks
// none of this itself: it pops an empty stack, reads a dict's value past the stack's end when
// a dict has an odd number of items, slices from a mark that lies above the stack, and pads
// its memo up to any id a BINPUT names; each corrupts memory or allocates gigabytes (fuzz
// findings: a bad free in ~Unpickler, a LONG_BINPUT of id 2^32 - 1).
enum class Effect {
  kPush,        // +1
  kPopPush,     // needs 1; -1 +1
  kPop2Push,    // needs 2; -2 +1
  kPop3Push,    // needs 3; -3 +1
  kMark,        // opens a frame
  kToMark,      // closes a frame and pushes what it built
  kPairsToMark, // the same, its items key-value pairs
  kIntoBelow,   // closes a frame into the container below its mark (APPENDS)
  kPairsBelow,  // the same, pairs (SETITEMS)
  kPut,         // needs 1; memoises it
  kGet,         // +1 from the memo
  kStop,
};

class PickleScan {
 public:
  PickleScan(std::string_view pickle, const std::string& path) : pickle_(pickle), path_(path) {}

  void run() {
    const std::size_t first = at_;
    if (static_cast<unsigned char>(byte()) != 0x80 || little(1) != 2) fail(fmt::format("byte {} is not PROTO 2, LibTorch's only protocol", first));
    while (true) {
      const std::size_t at = at_;
      const auto opcode = static_cast<unsigned char>(byte());
      const Effect effect = argument(opcode, at);
      if (effect == Effect::kStop) {
        if (frames_.size() != 1 || frames_.back() != 1) fail(fmt::format("its STOP at byte {} leaves {} values and {} marks, not one value", at, frames_.back(), frames_.size() - 1));
        return;
      }
      apply(effect, opcode, at);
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
  void take(std::uint64_t length, std::size_t at) {
    if (length > pickle_.size() - at_) fail(fmt::format("byte {} declares {} bytes, more than the {} left", at, length, pickle_.size() - at_));
    at_ += static_cast<std::size_t>(length);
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

  // Reads the opcode's argument; says what it does to the stack.
  Effect argument(unsigned char opcode, std::size_t at) {
    switch (opcode) {
      case '.': return Effect::kStop;
      case 'N': case ')': case ']': case '}': case 0x88: case 0x89: return Effect::kPush;  // NONE, EMPTY_*, NEWTRUE, NEWFALSE
      case 'K': little(1); return Effect::kPush;                                              // BININT1
      case 'M': little(2); return Effect::kPush;                                              // BININT2
      case 'J': little(4); return Effect::kPush;                                              // BININT
      case 'G': little(8); return Effect::kPush;                                              // BINFLOAT
      case 0x8a: take(little(1), at); return Effect::kPush;                                   // LONG1
      case 'X': take(little(4), at); return Effect::kPush;                                    // BINUNICODE
      case 'c': {                                                                             // GLOBAL module\nname\n
        const std::string_view module = line(), name = line();
        global(module, name);
        return Effect::kPush;
      }
      case 'Q': case 0x85: return Effect::kPopPush;             // BINPERSID, TUPLE1
      case 'R': case 'b': case 0x86: return Effect::kPop2Push;  // REDUCE, BUILD, TUPLE2
      case 0x81: return Effect::kPop2Push;                      // NEWOBJ (LibTorch's pops one, the spec's two and pushes one: -1 both)
      case 0x87: return Effect::kPop3Push;                      // TUPLE3
      case '(': return Effect::kMark;
      case 't': case 'l': return Effect::kToMark;               // TUPLE, LIST
      case 'd': return Effect::kPairsToMark;                    // DICT
      case 'e': return Effect::kIntoBelow;                      // APPENDS
      case 'u': return Effect::kPairsBelow;                     // SETITEMS
      case 'q': memo_id_ = little(1); return Effect::kPut;      // BINPUT
      case 'r': memo_id_ = little(4); return Effect::kPut;      // LONG_BINPUT
      case 'h': memo_id_ = little(1); return Effect::kGet;      // BINGET
      case 'j': memo_id_ = little(4); return Effect::kGet;      // LONG_BINGET
      default:
        fail(fmt::format("opcode 0x{:02x} at byte {} is not one LibTorch's unpickler reads", opcode, at));
    }
  }

  // Values in the innermost frame: what an opcode may take.
  void need(std::size_t values, unsigned char opcode, std::size_t at) const {
    if (frames_.back() < values)
      fail(fmt::format("opcode 0x{:02x} at byte {} takes {} values; the stack holds {} above its last mark", opcode, at, values, frames_.back()));
  }
  std::size_t close_frame(unsigned char opcode, std::size_t at, bool pairs) {
    if (frames_.size() < 2) fail(fmt::format("opcode 0x{:02x} at byte {} closes a mark that was never made", opcode, at));
    const std::size_t values = frames_.back();
    if (pairs && values % 2 != 0) fail(fmt::format("opcode 0x{:02x} at byte {} pairs an odd number of values ({})", opcode, at, values));
    frames_.pop_back();
    return values;
  }

  void apply(Effect effect, unsigned char opcode, std::size_t at) {
    switch (effect) {
      case Effect::kPush: ++frames_.back(); return;
      case Effect::kPopPush: need(1, opcode, at); return;
      case Effect::kPop2Push: need(2, opcode, at); frames_.back() -= 1; return;
      case Effect::kPop3Push: need(3, opcode, at); frames_.back() -= 2; return;
      case Effect::kMark: frames_.push_back(0); return;
      case Effect::kToMark: case Effect::kPairsToMark: close_frame(opcode, at, effect == Effect::kPairsToMark); ++frames_.back(); return;
      case Effect::kIntoBelow: case Effect::kPairsBelow:
        close_frame(opcode, at, effect == Effect::kPairsBelow);
        need(1, opcode, at);  // the container the items go into
        return;
      case Effect::kPut:
        need(1, opcode, at);
        if (memo_id_ > memo_size_) fail(fmt::format("byte {} memoises at id {} where the memo holds {}", at, memo_id_, memo_size_));
        if (memo_id_ == memo_size_) ++memo_size_;
        return;
      case Effect::kGet:
        if (memo_id_ >= memo_size_) fail(fmt::format("byte {} reads memo id {} where the memo holds {}", at, memo_id_, memo_size_));
        ++frames_.back();
        return;
      case Effect::kStop: return;
    }
  }

  std::string_view pickle_;
  const std::string& path_;
  std::size_t at_ = 0;
  std::vector<std::size_t> frames_{0};  // values above each mark, the bottom of the stack first
  std::uint64_t memo_id_ = 0, memo_size_ = 0;
};

}  // namespace

void check_data_pickle(std::string_view pickle, const std::string& path) { PickleScan(pickle, path).run(); }

}  // namespace game
