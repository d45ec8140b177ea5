#include "experiments/runner/run_folder.h"

#include <fmt/format.h>

#include "distributed/cluster.h"
#include "util/atomic_file.h"
#include "util/errors.h"

namespace game {

namespace fs = std::filesystem;

nlohmann::json read_json(const fs::path& path) {
  try {
    return nlohmann::json::parse(read_file(path.string()));
  } catch (const nlohmann::json::exception& e) {
    throw IoError(fmt::format("{}: not valid JSON ({})", path.string(), e.what()));
  }
}

void write_json(const fs::path& path, const nlohmann::json& j) { write_file_atomically(path.string(), j.dump(2) + "\n"); }

void claim_run_folder(const fs::path& out, const nlohmann::json& identity, const ExperimentOptions& options,
                      const std::vector<std::string>& subfolders) {
  const fs::path marker = out / "experiment.json";
  if (fs::exists(marker)) {
    const bool same = read_json(marker) == identity;
    if (options.force) {
      for (const auto& entry : fs::directory_iterator(out)) fs::remove_all(entry.path());
    } else if (!same) {
      throw InputError(fmt::format("{}: holds the results of another experiment or config (see {}); use another --out, or --force to replace them",
                                   out.string(), marker.string()));
    } else if (!options.resume) {
      throw InputError(fmt::format("{}: holds results of this experiment already; --resume to go on, --force to start over", out.string()));
    }
  } else if (fs::exists(out) && !fs::is_empty(out) && !options.force) {
    throw InputError(fmt::format("{}: is not empty and holds no experiment.json; use another --out, or --force", out.string()));
  }
  for (const auto& folder : subfolders) fs::create_directories(out / folder);
  fs::create_directories(out);
  write_json(marker, identity);
}

nlohmann::json stage_json(const fs::path& file, const std::function<nlohmann::json()>& make) {
  Cluster& ranks = world();
  if (ranks.broadcast(ranks.is_root() && fs::exists(file) ? "done" : "").empty()) {
    const nlohmann::json result = make();
    on_root(ranks, [&] { write_json(file, result); });
  }
  return read_json(file);
}

}  // namespace game
