#include "experiments/runner/run_folder.h"

#include <cstdio>

#include <fmt/format.h>

#include "distributed/cluster.h"
#include "experiments/runner/run_lock.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/json_text.h"

namespace game {

namespace fs = std::filesystem;

nlohmann::json read_json(const fs::path& path) {
  try {
    return read_json_file(path.string());
  } catch (const InputError& e) {
    throw IoError(e.what());  // a run folder's file, not the user's input
  }
}

void write_json(const fs::path& path, const nlohmann::json& j) { write_file_atomically(path.string(), j.dump(2) + "\n"); }

namespace {

bool is_lock(const fs::path& entry) { return entry.filename() == RunFolderLock::kFileName; }

// Whether the folder holds anything besides our lock and the temporaries of a run killed
// before it wrote experiment.json.
bool holds_anything(const fs::path& out) {
  if (!fs::exists(out)) return false;
  for (const auto& entry : fs::directory_iterator(out))
    if (!is_lock(entry.path()) && !is_temporary_file_name(entry.path().filename().string())) return true;
  return false;
}

// A run killed while writing leaves write_file_atomically's temporaries; a resume removes them
// (no other run writes here: the caller holds the lock) and says how many.
void remove_temporaries(const fs::path& out) {
  std::vector<fs::path> temporaries;
  for (const auto& entry : fs::recursive_directory_iterator(out))
    if (entry.is_regular_file() && is_temporary_file_name(entry.path().filename().string())) temporaries.push_back(entry.path());
  for (const auto& file : temporaries) fs::remove(file);
  if (!temporaries.empty()) {
    std::fprintf(stderr, "game: note: %s: removed %zu temporary file(s) left by an interrupted run\n", out.string().c_str(), temporaries.size());
    std::fflush(stderr);
  }
}

}  // namespace

void claim_run_folder(const fs::path& out, const nlohmann::json& identity, const ExperimentOptions& options,
                      const std::vector<std::string>& subfolders) {
  const fs::path marker = out / "experiment.json";
  if (fs::exists(marker)) {
    const bool same = read_json(marker) == identity;
    if (options.force) {
      for (const auto& entry : fs::directory_iterator(out))
        if (!is_lock(entry.path())) fs::remove_all(entry.path());
    } else if (!same) {
      throw InputError(fmt::format("{}: holds the results of another experiment or config (see {}); use another --out, or --force to replace them",
                                   out.string(), marker.string()));
    } else if (!options.resume) {
      throw InputError(fmt::format("{}: holds results of this experiment already; --resume to go on, --force to start over", out.string()));
    } else {
      remove_temporaries(out);
    }
  } else if (holds_anything(out) && !options.force) {
    throw InputError(fmt::format("{}: is not empty and holds no experiment.json; use another --out, or --force", out.string()));
  } else if (fs::exists(out)) {
    remove_temporaries(out);
  }
  create_folder(out.string());
  write_json(marker, identity);  // first: a run killed before it leaves the folder as it found it (but temporaries)
  for (const auto& folder : subfolders) create_folder((out / folder).string());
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
