// Models bundles (models/bank_file.h: a TorchScript zip whose structure must be the exporter's,
// checked before anything of it is loaded; its tensors read as data).

#include <string>

#include "fuzz_input.h"
#include "models/bank_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = game::fuzz::write_scratch(std::string(reinterpret_cast<const char*>(data), size));
  game::fuzz::expect_only_project_errors("fuzz_models_bundle", [&] { game::load_bank(path); });
  return 0;
}
