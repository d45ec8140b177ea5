// Dataset files (data/dataset_file.h: a torch.load-able dict of tensors and a JSON meta).

#include <string>

#include "data/dataset_file.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = game::fuzz::write_scratch(std::string(reinterpret_cast<const char*>(data), size));
  game::fuzz::expect_only_project_errors("fuzz_dataset_file", [&] { game::load_dataset(path); });
  return 0;
}
