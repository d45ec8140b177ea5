// Mapping strings ("x,x_dot,x,x_dot|Neutral,Left,Right,Left,Right", names or indices) as
// `--mapping` and the configs give them, parsed against Mountain Car's and Keepaway's tasks.
// The first byte picks the task pair; the rest is the text.

#include <string>
#include <utility>
#include <vector>

#include "envs/registry.h"
#include "fuzz_input.h"
#include "mapping/intertask_mapping.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::vector<std::pair<game::TaskSpec, game::TaskSpec>> pairs = {
      {game::task_spec("mc2d"), game::task_spec("mc3d")},
      {game::task_spec("keepaway-3v2"), game::task_spec("keepaway-4v3")},
  };
  if (size == 0) return 0;
  const auto& tasks = pairs[data[0] % pairs.size()];
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  game::fuzz::expect_only_project_errors("fuzz_mapping", [&] { game::parse_mapping(text, tasks.first, tasks.second); });
  return 0;
}
