#pragma once
// The "searchers" key of an experiment config: {"NAME": {settings}, ...}, every name a
// registered searcher (search/searcher_factory.h). They run, and their rows appear, in the
// registry's order whatever the file's order (JSON objects have none), so that adding a
// searcher to a config leaves the others' files and rows where they were.
//
// A key "NAME@OBJECTIVE" is searcher NAME maximising another offline score than the paper's
// fitness (objectives/objective_factory.h: discriminative, transferred-value, model-rollout),
// e.g. {"rmhc": {}, "rmhc@discriminative": {}}: its own row, search file and transfer agent.
//
// Two keys of a searcher's object are the experiment's, not the searcher's: "fes" and
// "trials" override search_fes and search_trials for that searcher (e.g. exact-actions at
// the network-tuple cost of another's budget: {"exact-actions": {"fes": 667}}).

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "util/config_reader.h"
#include "experiments/runner/transfer_domain.h"

namespace game {

using SearcherSettings = std::vector<std::pair<std::string, nlohmann::json>>;

// Reads "searchers" into `out` when present (replacing the defaults). Refuses a non-object, an
// unknown searcher or objective, bad settings, and a config without every one of `required` (the
// searchers the domain's hypotheses compare).
void read_searchers(ConfigReader& reader, SearcherSettings& out, const std::vector<std::string>& required);

// {"NAME": the searcher's full settings}, for the run folder's identity and the summary.
nlohmann::json searchers_json(const SearcherSettings& searchers);

// One plan per searcher: `trials` trials of `fes` FEs (one trial for a deterministic searcher).
std::vector<SearchPlan> search_plans(const SearcherSettings& searchers, int trials, long fes);

// The searchers' names (the config's keys), in their order.
std::vector<std::string> searcher_list(const SearcherSettings& searchers);

}  // namespace game
