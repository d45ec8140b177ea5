#pragma once
// The experiment pipeline over any TransferDomain (transfer_domain.h): the stages in order,
// each skipped when its file exists (resume), the transfer trials spread over
// `options.threads` threads. Returns the summary (also written to OUT/summary.json) and, with
// options.report_script, draws the report.

#include <nlohmann/json.hpp>

#include "experiments/runner/run_folder.h"
#include "experiments/runner/transfer_domain.h"

namespace game {

nlohmann::json run_experiment(TransferDomain& domain, const ExperimentOptions& options, const ExperimentProgress& progress = {});

}  // namespace game
