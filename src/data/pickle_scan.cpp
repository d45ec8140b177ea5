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
// findings: a bad free in ~Unpickler, a LONG_BINPUT of id 290,138,112).
struct Effect {
  enum Kind {
    kValues,     // takes `takes` values above the last mark, pushes one
    kMark,       // opens a frame
    kClose,      // closes a frame, pushes what it built (TUPLE, LIST, DICT)
    kCloseInto,  // closes a frame into the container below its mark (APPENDS, SETITEMS)
    kPut,        // needs one value; memoises it at memo_id
    kGet,        // pushes the memo's memo_id
    kStop,
  } kind;
  int takes = 0;
  bool pairs = false;  // a frame of key-value pairs
  std::uint64_t memo_id = 0;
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
      if (effect.kind == Effect::kStop) {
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
      case '.': return {Effect::kStop};
      case 'N': case ')': case ']': case '}': case 0x88: case 0x89: return {Effect::kValues};  // NONE, EMPTY_*, NEWTRUE, NEWFALSE
      case 'K': little(1); return {Effect::kValues};                                              // BININT1
      case 'M': little(2); return {Effect::kValues};                                              // BININT2
      case 'J': little(4); return {Effect::kValues};                                              // BININT
      case 'G': little(8); return {Effect::kValues};                                              // BINFLOAT
      case 0x8a: take(little(1), at); return {Effect::kValues};                                   // LONG1
      case 'X': take(little(4), at); return {Effect::kValues};                                    // BINUNICODE
      case 'c': {                                                                                 // GLOBAL module\nname\n
        const std::string_view module = line(), name = line();
        global(module, name);
        return {Effect::kValues};
      }
      case 'Q': case 0x85: return {Effect::kValues, 1};             // BINPERSID, TUPLE1
      case 'R': case 'b': case 0x86: return {Effect::kValues, 2};   // REDUCE, BUILD, TUPLE2
      case 0x81: return {Effect::kValues, 2};                       // NEWOBJ (LibTorch's pops one, the spec's two and pushes one: -1 both)
      case 0x87: return {Effect::kValues, 3};                       // TUPLE3
      case '(': return {Effect::kMark};
      case 't': case 'l': return {Effect::kClose};                  // TUPLE, LIST
      case 'd': return {Effect::kClose, 0, true};                   // DICT
      case 'e': return {Effect::kCloseInto};                        // APPENDS
      case 'u': return {Effect::kCloseInto, 0, true};               // SETITEMS
      case 'q': return {Effect::kPut, 0, false, little(1)};         // BINPUT
      case 'r': return {Effect::kPut, 0, false, little(4)};         // LONG_BINPUT
      case 'h': return {Effect::kGet, 0, false, little(1)};         // BINGET
      case 'j': return {Effect::kGet, 0, false, little(4)};         // LONG_BINGET
      default:
        fail(fmt::format("opcode 0x{:02x} at byte {} is not one LibTorch's unpickler reads", opcode, at));
    }
  }

  // Values in the innermost frame: what an opcode may take.
  void need(std::size_t values, unsigned char opcode, std::size_t at) const {
    if (frames_.back() < values)
      fail(fmt::format("opcode 0x{:02x} at byte {} takes {} values; the stack holds {} above its last mark", opcode, at, values, frames_.back()));
  }
  void close_frame(unsigned char opcode, std::size_t at, bool pairs) {
    if (frames_.size() < 2) fail(fmt::format("opcode 0x{:02x} at byte {} closes a mark that was never made", opcode, at));
    if (pairs && frames_.back() % 2 != 0)
      fail(fmt::format("opcode 0x{:02x} at byte {} pairs an odd number of values ({})", opcode, at, frames_.back()));
    frames_.pop_back();
  }

  void apply(const Effect& effect, unsigned char opcode, std::size_t at) {
    switch (effect.kind) {
      case Effect::kValues:
        need(static_cast<std::size_t>(effect.takes), opcode, at);
        frames_.back() = frames_.back() - static_cast<std::size_t>(effect.takes) + 1;
        return;
      case Effect::kMark: frames_.push_back(0); return;
      case Effect::kClose: close_frame(opcode, at, effect.pairs); ++frames_.back(); return;
      case Effect::kCloseInto:
        close_frame(opcode, at, effect.pairs);
        need(1, opcode, at);  // the container the items go into
        return;
      case Effect::kPut:
        need(1, opcode, at);
        if (effect.memo_id > memo_size_) fail(fmt::format("byte {} memoises at id {} where the memo holds {}", at, effect.memo_id, memo_size_));
        if (effect.memo_id == memo_size_) ++memo_size_;
        return;
      case Effect::kGet:
        if (effect.memo_id >= memo_size_) fail(fmt::format("byte {} reads memo id {} where the memo holds {}", at, effect.memo_id, memo_size_));
        ++frames_.back();
        return;
      case Effect::kStop: return;
    }
  }

  std::string_view pickle_;
  const std::string& path_;
  std::size_t at_ = 0;
  std::vector<std::size_t> frames_{0};  // values above each mark, the bottom of the stack first
  std::uint64_t memo_size_ = 0;
};

}  // namespace

void check_data_pickle(std::string_view pickle, const std::string& path) { PickleScan(pickle, path).run(); }

}  // namespace game
