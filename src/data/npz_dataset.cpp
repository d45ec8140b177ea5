#include "data/npz_dataset.h"

#include <algorithm>
#include <map>
#include <optional>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "data/dataset_arrays.h"
#include "data/npy_file.h"
#include "util/errors.h"

namespace game {

TransitionDataset dataset_from_npz(const TaskSpec& task, const std::string& bytes, const std::string& path) {
  const std::map<std::string, NpyArray> found = parse_npz(bytes, path);
  const std::vector<std::string> known = {"states", "actions", "next_states", "rewards", "terminated"};
  for (const auto& entry : found)
    if (std::find(known.begin(), known.end(), entry.first) == known.end())
      throw InputError(fmt::format("{}: unknown array '{}' (known: {})", path, entry.first, fmt::join(known, ", ")));
  auto required = [&](const char* name) {
    if (found.count(name) == 0) throw InputError(fmt::format("{}: no array '{}' (needed: states, actions, next_states)", path, name));
    return found.at(name).view();
  };
  auto optional = [&](const char* name) { return found.count(name) != 0 ? std::optional<ArrayView>(found.at(name).view()) : std::nullopt; };
  const TransitionArrays arrays{required("states"), required("actions"), required("next_states"), optional("rewards"), optional("terminated")};
  return dataset_from_arrays(task, arrays, path);
}

}  // namespace game
