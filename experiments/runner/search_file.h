#pragma once
// A search stage's file (OUT/search/NAME.json, fitness/search_trials.h's form) read back on
// --resume: it is a file on disk, so whatever later stages and the reports read of it (each
// trial's mapping, its description, fitness and counters, MASTER's action scores, MAP-Elites'
// archive) is checked first, and a file edited, truncated into other JSON or planted is one
// error naming the file and the field. A mapping's description and names must be its genes'
// (the reports print them), and its paper fitness, where a fitness is given to re-derive it,
// the fitness of its genes.

#include <string>

#include <nlohmann/json.hpp>

#include "envs/environment.h"
#include "search/mapping_fitness.h"

namespace game {

struct SearchFileSpec {
  int trials = 1;
  bool other_objective = false;     // a search on another objective than the paper's records paper_fitness
  MappingFitness* paper = nullptr;  // re-derives each mapping's paper fitness when given
};

// Throws IoError "FILE: WHAT (remove it to run the search again)".
void check_search_file(const nlohmann::json& search, const SearchFileSpec& spec, const TaskSpec& source, const TaskSpec& target,
                       const std::string& file);

// The same for one record of a mapping ({"state", "action", "fitness", ...}), `where` naming it.
void check_mapping_record(const nlohmann::json& record, const TaskSpec& source, const TaskSpec& target, const std::string& file,
                          const std::string& where);

}  // namespace game
