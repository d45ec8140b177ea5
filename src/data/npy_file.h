#pragma once
// NumPy's .npy arrays and .npz archives (numpy.save, numpy.savez), read strictly and as data:
// `game data import` takes a user's arrays this way. An .npy is the magic "\x93NUMPY", a version
// (1.0, 2.0 or 3.0), a header that is a Python dict literal of exactly 'descr', 'fortran_order'
// and 'shape', and the raw data. Read here: a plain type (kind and size, such as '<f4' or '|b1':
// which types an array may have, dataset_from_arrays says), fortran_order False (C order), any
// shape, and data of exactly the shape's size. Anything else (an object array, whose data is a
// pickle: never unpickled; datetimes or structured types; Fortran order; a header that is not
// that literal; data short or long) is refused with one line naming the file, the array and what
// is wrong. An .npz is a zip of NAME.npy entries, stored as numpy.savez
// writes them (numpy.savez_compressed's deflated entries are refused, naming the fix).

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "data/dataset_arrays.h"

namespace game {

struct NpyArray {
  std::string dtype;
  std::vector<std::int64_t> shape;
  std::string_view data;  // into the bytes parsed

  ArrayView view() const { return {dtype, shape, data.data()}; }
};

// `origin` names the array in messages ("FILE.npz: states.npy"). Throws IoError.
NpyArray parse_npy(std::string_view bytes, const std::string& origin);

// The arrays of an .npz held in `bytes` (which must outlive them), by name without ".npy".
// Throws IoError naming `path`.
std::map<std::string, NpyArray> parse_npz(const std::string& bytes, const std::string& path);

}  // namespace game
