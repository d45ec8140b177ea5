#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "data/npy_file.h"
#include "util/errors.h"

namespace game {
namespace {

// An .npy as numpy.lib.format writes one: magic, version, header length, the header padded with
// spaces and a newline, then `data`.
std::string npy(const std::string& dict, const std::string& data, int major = 1) {
  std::string header = dict;
  const std::size_t prefix = major == 1 ? 10 : 12;
  while ((prefix + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  std::string out = "\x93NUMPY";
  out += static_cast<char>(major);
  out += '\0';
  const auto length = static_cast<std::uint32_t>(header.size());
  out += static_cast<char>(length & 0xFF);
  out += static_cast<char>((length >> 8) & 0xFF);
  if (major != 1) out += std::string{static_cast<char>((length >> 16) & 0xFF), static_cast<char>(length >> 24)};
  return out + header + data;
}

std::string refusal(const std::string& bytes) {
  try {
    parse_npy(bytes, "a.npz: states.npy");
  } catch (const IoError& e) {
    return e.what();
  }
  return "";
}

TEST(Npy, ReadsTheArraysNumpyWrites) {
  const NpyArray a = parse_npy(npy("{'descr': '<f8', 'fortran_order': False, 'shape': (2, 3), }", std::string(48, '\0')), "x");
  EXPECT_EQ(a.dtype, "<f8");
  EXPECT_EQ(a.shape, (std::vector<std::int64_t>{2, 3}));
  EXPECT_EQ(a.data.size(), 48u);
  EXPECT_EQ(parse_npy(npy("{'descr': '|b1', 'fortran_order': False, 'shape': (5,), }", std::string("\1\0\1\0\0", 5), 2), "x").shape,
            std::vector<std::int64_t>{5});
  EXPECT_TRUE(parse_npy(npy("{'descr': '<i8', 'fortran_order': False, 'shape': (), }", std::string(8, '\0'), 3), "x").shape.empty());
  EXPECT_EQ(parse_npy(npy("{'descr': '<U3', 'fortran_order': False, 'shape': (2,), }", std::string(24, 'a')), "x").dtype, "<U3");  // judged later
}

TEST(Npy, RefusesWhatIsNotExactlyThatFormatNamingTheArray) {
  const std::string ok_header = "{'descr': '<f4', 'fortran_order': False, 'shape': (2,), }";
  const std::string eight(8, '\0');
  const std::pair<std::string, std::string> cases[] = {
      {"no magic " + eight, "no \\x93NUMPY magic"},
      {npy(ok_header, eight, 4), "version 4.0"},
      {npy("{'descr': '<f4', 'descr': '<f4', 'fortran_order': False, 'shape': (2,), }", eight), "the key 'descr' twice"},
      {npy("{'descr': '<f4', 'fortran_order': False, 'shape': (2,), 'extra': (1,), }", eight), "unknown key 'extra'"},
      {npy("{'descr': '<f4', 'shape': (2,), }", eight), "without all of"},
      {npy("{'descr': '<f4', 'fortran_order': True, 'shape': (2,), }", eight), "Fortran order"},
      {npy("{'descr': '<f4', 'fortran_order': False, 'shape': (2), }", eight), "',' expected in the shape"},
      {npy("{'descr': '<f4', 'fortran_order': False, 'shape': (2,), } x", eight), "text after the header"},
      {npy("{'descr': '<f\\4', 'fortran_order': False, 'shape': (2,), }", eight), "not plain printable ASCII"},
      {npy(ok_header, std::string(7, '\0')), "7 bytes of data where its shape and dtype need 8"},
      {npy(ok_header, std::string(9, '\0')), "9 bytes of data where its shape and dtype need 8"},
      {npy("{'descr': '|O', 'fortran_order': False, 'shape': (1,), }", eight), "an object array is a pickle, and files are data, never unpickled"},
      {npy("{'descr': '<M8[ns]', 'fortran_order': False, 'shape': (1,), }", eight), "not a plain NumPy type"},
      {npy(ok_header, eight).substr(0, 30), "truncated .npy header"},
      {npy("{'descr': '<f4', 'fortran_order': False, 'shape': (99999999999999999999,), }", eight), "a dimension too large"},
  };
  for (const auto& [bytes, what] : cases) {
    const std::string message = refusal(bytes);
    EXPECT_EQ(message.rfind("a.npz: states.npy: ", 0), 0u) << message;
    EXPECT_NE(message.find(what), std::string::npos) << message << "\n  expected: " << what;
  }
}

}  // namespace
}  // namespace game
