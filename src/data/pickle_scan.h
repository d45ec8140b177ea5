#pragma once
// A dataset's pickle (data.pkl inside its zip) walked opcode by opcode before LibTorch's
// unpickler sees it: every length the pickle declares (a string's, a byte string's, a frame's)
// must lie inside the pickle, so a small file cannot make the unpickler allocate gigabytes
// (a string declared 27 GB long; the fuzzer's "oom"); every opcode finds on the stack the
// values it takes, above the last mark, and every memo id it reads or writes exists or comes
// next, as LibTorch's unpickler assumes without checking; and the only globals it may name are
// the ones a file of tensors and strings holds (torch's tensor rebuilding, its storage types,
// OrderedDict and TorchScript's type tag). Anything else is refused naming the file.

#include <string>
#include <string_view>

namespace game {

// Throws IoError "PATH: WHAT" when `pickle` is not such a pickle.
void check_data_pickle(std::string_view pickle, const std::string& path);

}  // namespace game
