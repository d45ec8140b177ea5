// `game data import`'s arrays (data/npz_dataset.h): the input is an .npz, read as the arrays of a
// two-variable, three-action task of the user's own.

#include <string>

#include "data/npz_dataset.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const game::TaskSpec task{"fuzz-task", {{"x", -1.2, 0.6}, {"v", -0.07, 0.07}}, {"Left", "Neutral", "Right"}};
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  game::fuzz::expect_only_project_errors("fuzz_npz_dataset", [&] { game::dataset_from_npz(task, bytes, "fuzz.npz"); });
  return 0;
}
