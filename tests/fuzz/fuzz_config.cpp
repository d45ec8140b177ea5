// Every JSON config a user writes: the Mountain Car and Keepaway experiment configs, the H5
// study's (for each domain) and a models grid. The first byte picks the reader; the rest is the
// file's text. Text that is not JSON is the JSON parser's to refuse (it is not ours), so only
// parsed documents reach the readers.

#include <nlohmann/json.hpp>

#include "experiments/runner/h5_config.h"
#include "experiments/runner/keepaway_config.h"
#include "experiments/runner/mountain_car_config.h"
#include "fuzz_input.h"
#include "models/grid.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const nlohmann::json j = nlohmann::json::parse(data + 1, data + size, nullptr, false);
  if (j.is_discarded()) return 0;
  game::fuzz::expect_only_project_errors("fuzz_config", [&] {
    switch (data[0] % 5) {
      case 0: game::MountainCarExperimentConfig::from_json(j, "fuzz.json"); break;
      case 1: game::KeepawayExperimentConfig::from_json(j, "fuzz.json"); break;
      case 2: game::H5Config::from_json(j, "fuzz.json", "mountain-car"); break;
      case 3: game::H5Config::from_json(j, "fuzz.json", "keepaway"); break;
      default: game::grid_from_json(j, "fuzz.json").validate("fuzz.json"); break;
    }
  });
  return 0;
}
