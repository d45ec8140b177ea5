#include "data/npy_file.h"

#include <cstring>
#include <limits>
#include <set>

#include <fmt/format.h>

#include "util/errors.h"
#include "util/zip_structure.h"

namespace game {

namespace {

constexpr std::string_view kMagic = "\x93NUMPY";

// The bytes of one element of a plain NumPy type: a byte order, a kind (bool, int, uint, float,
// complex, bytes, unicode, void) and a size ('<f4', '|b1', '<U3'); 0 for anything else (objects,
// datetimes, structured types). Which types an array may have is dataset_from_arrays's to say,
// so the CLI and Python refuse a wrong one with one message.
std::size_t item_size(const std::string& descr) {
  if (descr.size() < 3 || std::string_view("<>|=").find(descr[0]) == std::string_view::npos) return 0;
  const char kind = descr[1];
  if (std::string_view("biufcSUV").find(kind) == std::string_view::npos) return 0;
  std::size_t size = 0;
  for (std::size_t k = 2; k < descr.size(); ++k) {
    if (descr[k] < '0' || descr[k] > '9' || size > (std::size_t{1} << 32)) return 0;
    size = size * 10 + static_cast<std::size_t>(descr[k] - '0');
  }
  return kind == 'U' ? 4 * size : size;
}
constexpr std::int64_t kMaxDimension = std::int64_t{1} << 48;  // beyond any file that fits in memory

// The header: a Python dict literal, {'descr': '<f4', 'fortran_order': False, 'shape': (3, 2), }
// as numpy.lib.format writes it, then spaces and a newline. Nothing else is accepted.
class HeaderParser {
 public:
  HeaderParser(std::string_view text, const std::string& origin) : text_(text), origin_(origin) {}

  NpyArray parse() {
    NpyArray array;
    bool fortran = true;
    std::set<std::string> seen;
    expect('{');
    while (skip_spaces(), peek() != '}') {
      const std::string key = quoted();
      if (!seen.insert(key).second) fail(fmt::format("the key '{}' twice", key));
      expect(':');
      skip_spaces();
      if (key == "descr")
        array.dtype = quoted();
      else if (key == "fortran_order")
        fortran = boolean();
      else if (key == "shape")
        array.shape = tuple();
      else
        fail(fmt::format("an unknown key '{}' (an .npy header has 'descr', 'fortran_order' and 'shape')", key));
      skip_spaces();
      if (peek() != '}') expect(',');
    }
    ++at_;
    while (at_ + 1 < text_.size() && text_[at_] == ' ') ++at_;
    if (at_ + 1 != text_.size() || text_[at_] != '\n') fail("text after the header's dict");
    if (seen.size() != 3) fail("a header without all of 'descr', 'fortran_order' and 'shape'");
    if (fortran) throw IoError(fmt::format("{}: the array is in Fortran order; save a C-order array (numpy.ascontiguousarray)", origin_));
    return array;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw IoError(fmt::format("{}: not a NumPy .npy header ({} at byte {} of the header)", origin_, what, at_));
  }
  char peek() const { return at_ < text_.size() ? text_[at_] : '\0'; }
  void skip_spaces() {
    while (peek() == ' ') ++at_;
  }
  void expect(char c) {
    skip_spaces();
    if (peek() != c) fail(fmt::format("'{}' expected", c));
    ++at_;
  }
  std::string quoted() {
    expect('\'');
    const std::size_t end = text_.find('\'', at_);
    if (end == std::string_view::npos || end - at_ > 64) fail("an unterminated or overlong string");
    std::string s(text_.substr(at_, end - at_));
    for (char c : s)
      if (c < ' ' || c > '~' || c == '\\') fail("a string that is not plain printable ASCII");
    at_ = end + 1;
    return s;
  }
  bool boolean() {
    for (const auto& [word, value] : {std::pair<std::string_view, bool>{"True", true}, {"False", false}})
      if (text_.substr(at_, word.size()) == word) {
        at_ += word.size();
        return value;
      }
    fail("True or False expected");
  }
  std::vector<std::int64_t> tuple() {
    std::vector<std::int64_t> shape;
    expect('(');
    while (skip_spaces(), peek() != ')') {
      std::int64_t d = 0;
      if (peek() < '0' || peek() > '9') fail("a dimension expected");
      for (; peek() >= '0' && peek() <= '9'; ++at_) {
        d = d * 10 + (peek() - '0');
        if (d > kMaxDimension) fail("a dimension too large");
      }
      shape.push_back(d);
      skip_spaces();
      if (peek() == ',')
        ++at_;
      else if (shape.size() == 1 || peek() != ')')  // (3) is no tuple: Python writes (3,)
        fail("',' expected in the shape");
    }
    ++at_;
    return shape;
  }

  std::string_view text_;
  const std::string& origin_;
  std::size_t at_ = 0;
};

template <typename T>
T little_endian(std::string_view bytes, std::size_t at) {
  T value;
  std::memcpy(&value, bytes.data() + at, sizeof(T));
  return value;
}

}  // namespace

NpyArray parse_npy(std::string_view bytes, const std::string& origin) {
  if (bytes.size() < 10 || bytes.substr(0, kMagic.size()) != kMagic)
    throw IoError(fmt::format("{}: not a NumPy .npy array (no \\x93NUMPY magic)", origin));
  const int major = static_cast<unsigned char>(bytes[6]), minor = static_cast<unsigned char>(bytes[7]);
  if (major < 1 || major > 3 || minor != 0)
    throw IoError(fmt::format("{}: .npy format version {}.{} (this build reads 1.0, 2.0 and 3.0)", origin, major, minor));
  const std::size_t length_bytes = major == 1 ? 2 : 4;
  if (bytes.size() < 8 + length_bytes) throw IoError(fmt::format("{}: truncated .npy header", origin));
  const std::size_t header_length = major == 1 ? little_endian<std::uint16_t>(bytes, 8) : little_endian<std::uint32_t>(bytes, 8);
  const std::size_t data_start = 8 + length_bytes + header_length;
  if (header_length > bytes.size() || data_start > bytes.size()) throw IoError(fmt::format("{}: truncated .npy header", origin));
  NpyArray array = HeaderParser(bytes.substr(8 + length_bytes, header_length), origin).parse();

  const std::size_t item = item_size(array.dtype);
  if (item == 0) {
    const bool object = array.dtype.size() == 2 && array.dtype[1] == 'O';
    throw IoError(fmt::format("{}: dtype '{}' is refused: {} (arrays here are '<f4', '<f8', '<i8' or '|b1')", origin, array.dtype,
                              object ? "an object array is a pickle, and files are data, never unpickled" : "not a plain NumPy type"));
  }
  long double expected = static_cast<long double>(item);
  for (std::int64_t d : array.shape) expected *= static_cast<long double>(d);
  const std::size_t data_size = bytes.size() - data_start;
  if (expected != static_cast<long double>(data_size))
    throw IoError(fmt::format("{}: {} bytes of data where its shape and dtype need {:.0f} (truncated or edited)", origin, data_size,
                              static_cast<double>(expected)));
  array.data = bytes.substr(data_start);
  return array;
}

std::map<std::string, NpyArray> parse_npz(const std::string& bytes, const std::string& path) {
  std::map<std::string, NpyArray> arrays;
  for (const ZipEntry& e : check_zip_structure(bytes, path, "NumPy .npz archive")) {
    const std::string origin = fmt::format("{}: {}", path, e.name);
    if (e.name.size() <= 4 || e.name.compare(e.name.size() - 4, 4, ".npy") != 0)
      throw IoError(fmt::format("{}: an entry that is not an .npy array (an .npz holds NAME.npy entries, as numpy.savez writes)", origin));
    if (e.method != 0 || e.size != e.uncompressed_size)
      throw IoError(fmt::format("{}: a compressed entry (numpy.savez_compressed); write the arrays with numpy.savez", origin));
    const std::string name = e.name.substr(0, e.name.size() - 4);
    if (!arrays.emplace(name, parse_npy(entry_bytes(bytes, e), origin)).second) throw IoError(fmt::format("{}: the array '{}' twice", path, name));
  }
  return arrays;
}

}  // namespace game
