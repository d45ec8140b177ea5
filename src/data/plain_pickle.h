#pragma once
// torch::pickle_save without TorchScript's type tags. pickle_save wraps every dict and list in
// torch.jit._pickle.restore_type_tag (for TorchScript's static types), which Python's
// torch.load(weights_only=True) refuses (torch 1.13: "Unsupported class"); without the tags the
// file holds only what weights_only allows (dicts, strings, tensors), so Python can read it
// without running any pickle code. LibTorch's pickle_load reads both.

#include <vector>

#include <ATen/core/ivalue.h>

namespace game {

std::vector<char> plain_pickle_save(const c10::IValue& value);

}  // namespace game
