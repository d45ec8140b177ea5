#pragma once
// An experiment's run folder: it belongs to one experiment and config (experiment.json says
// which), each stage leaves its file there as it finishes (written atomically), and a stage
// whose file exists is read back instead of run again, so a killed run resumes where it was.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace game {

struct ExperimentOptions {
  std::string out = "results/mc";
  bool resume = false;
  bool force = false;
  int threads = 1;
  std::string report_script;  // full path, drawn after the summary (report_script.h); empty: none
};

// stage, done, total
using ExperimentProgress = std::function<void(const std::string& stage, long done, long total)>;

nlohmann::json read_json(const std::filesystem::path& path);
void write_json(const std::filesystem::path& path, const nlohmann::json& j);

// The folder is new (created with `subfolders`), or holds this experiment and config and
// --resume is given (the temporaries of an interrupted write are then removed); --force
// empties it first. Anything else is refused with InputError. The caller holds the folder's
// RunFolderLock (run_lock.h), which is left in place.
void claim_run_folder(const std::filesystem::path& out, const nlohmann::json& identity, const ExperimentOptions& options,
                      const std::vector<std::string>& subfolders);

// A stage's JSON file: read back when it exists, otherwise made (by every rank: `make` may
// hand out work over the ranks, distributed/cluster.h) and written by the root, then read
// back by every rank.
nlohmann::json stage_json(const std::filesystem::path& file, const std::function<nlohmann::json()>& make);

}  // namespace game
