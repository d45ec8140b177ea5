#pragma once
// A search stage's file (OUT/search/NAME.json, fitness/search_trials.h's form) read back on
// --resume: it is a file on disk, so whatever later stages read of it (each trial's mapping,
// fitness and counters, MASTER's action scores, MAP-Elites' archive) is checked first, and a
// file edited, truncated into other JSON or planted is one error naming the file and the field.

#include <string>

#include <nlohmann/json.hpp>

#include "envs/environment.h"

namespace game {

// Throws IoError "FILE: WHAT (remove it to run the search again)" unless `search` holds
// `trials` trials, each with a mapping from `target` to `source`, its fitness and counters (and
// its paper_fitness where `paper_fitness_recorded`: a search on another objective).
void check_search_file(const nlohmann::json& search, int trials, bool paper_fitness_recorded, const TaskSpec& source, const TaskSpec& target,
                       const std::string& file);

// The same for one record of a mapping ({"state", "action", "fitness", ...}), `where` naming it.
void check_mapping_record(const nlohmann::json& record, const TaskSpec& source, const TaskSpec& target, const std::string& file,
                          const std::string& where);

}  // namespace game
