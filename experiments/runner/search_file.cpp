#include "experiments/runner/search_file.h"

#include <cmath>

#include <fmt/format.h>

#include "experiments/runner/record_fields.h"
#include "mapping/intertask_mapping.h"
#include "util/errors.h"
#include "util/json_integer.h"
#include "util/json_text.h"

namespace game {

namespace {

constexpr long double kMaxCount = 9.2e18;

class SearchFileCheck {
 public:
  SearchFileCheck(const TaskSpec& source, const TaskSpec& target, const std::string& file, MappingFitness* paper = nullptr)
      : source_(source), target_(target), file_(file), paper_(paper) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw IoError(fmt::format("{}: {} {} (remove it to run the search again)", file_, where, what));
  }
  void expect(const std::string& where, const std::string& problem) const {
    if (!problem.empty()) fail(where, problem);
  }

  // A mapping from target to source: its genes, its fitness, and its description and names
  // where it has them; `fitness_key` its paper fitness, re-derived where a fitness is given.
  IntertaskMapping mapping(const nlohmann::json& object, const std::string& where, double max_fitness, const char* fitness_key = nullptr) const {
    if (!object.is_object()) fail(where, fmt::format("must be an object, got {}", brief_json(object)));
    const auto m = static_cast<std::size_t>(target_.num_state_variables()), v = static_cast<std::size_t>(target_.num_actions());
    expect(where, record::integers(object, "state", 0, source_.num_state_variables() - 1, m, m));
    expect(where, record::integers(object, "action", 0, source_.num_actions() - 1, v, v));
    expect(where, record::number(object, "fitness", -1e300, max_fitness));
    const IntertaskMapping genes{object.at("state").get<std::vector<int>>(), object.at("action").get<std::vector<int>>()};
    if (object.contains("description") && object.at("description") != describe(genes, source_, target_))
      fail(where, "'description' is not its genes' (edited?)");
    if (object.contains("names") && object.at("names") != mapping_names_json(genes, source_, target_))
      fail(where, "'names' are not its genes' (edited?)");
    if (paper_ && fitness_key) {
      expect(where, record::number(object, fitness_key, -1e300, 1.0));
      const double recorded = object.at(fitness_key).get<double>(), own = paper_->fitness(genes);
      if (std::fabs(recorded - own) > 1e-9 * std::max(1.0, std::fabs(own)))
        fail(where, fmt::format("'{}' {:.12g} is not its mapping's fitness {:.12g} (edited?)", fitness_key, recorded, own));
    }
    return genes;
  }

  void trial(const nlohmann::json& t, const std::string& where, const SearchFileSpec& spec) const {
    // The paper's fitness is a mean of 1 - MSE: at most 1; another objective's score any number.
    mapping(t, where, spec.other_objective ? 1e300 : 1.0, spec.other_objective ? "paper_fitness" : "fitness");
    for (const char* key : {"fes", "comparisons", "network_tuples"}) expect(where, record::integer(t, key, 0, kMaxCount));
    expect(where, record::integer(t, "fes_to_best", 0, t.at("fes").get<long double>()));
    expect(where, record::integer(t, "comparisons_to_best", 0, t.at("comparisons").get<long double>()));
    expect(where, record::integer(t, "network_tuples_to_best", 0, t.at("network_tuples").get<long double>()));
    expect(where, record::numbers(t, "trace", -1e300, 1e300));
    if (t.contains("action_scores")) {
      const nlohmann::json& scores = t.at("action_scores");
      if (!scores.is_array() || scores.size() != static_cast<std::size_t>(target_.num_actions()))
        fail(where, fmt::format("'action_scores' must hold one row per target action ({})", target_.num_actions()));
      for (const auto& row : scores)
        if (!record::numbers({{"row", row}}, "row", -1e300, 1.0).empty() || row.size() != static_cast<std::size_t>(source_.num_actions()))
          fail(where, fmt::format("'action_scores' rows must hold one score per source action ({}), each at most 1", source_.num_actions()));
    }
    if (t.contains("archive")) {
      const nlohmann::json& archive = t.at("archive");
      if (!archive.is_array()) fail(where, "'archive' must be a list of cells");
      for (std::size_t c = 0; c < archive.size(); ++c)
        mapping(archive[c], fmt::format("{} archive cell {}", where, c), spec.other_objective ? 1e300 : 1.0, spec.other_objective ? nullptr : "fitness");
    }
  }

 private:
  const TaskSpec& source_;
  const TaskSpec& target_;
  const std::string& file_;
  MappingFitness* paper_;
};

}  // namespace

void check_search_file(const nlohmann::json& search, const SearchFileSpec& spec, const TaskSpec& source, const TaskSpec& target,
                       const std::string& file) {
  const SearchFileCheck check(source, target, file, spec.paper);
  if (!search.is_object()) check.fail("the search", fmt::format("must be a JSON object, got {}", brief_json(search)));
  if (!search.contains("trials")) check.fail("the search", "has no 'trials'");
  const nlohmann::json& list = search.at("trials");
  if (!list.is_array() || list.size() != static_cast<std::size_t>(spec.trials))
    check.fail("the search", fmt::format("'trials' must be a list of the plan's {} trials, got {}", spec.trials, brief_json(list)));
  for (std::size_t t = 0; t < list.size(); ++t) check.trial(list[t], fmt::format("trial {}", t), spec);
}

void check_mapping_record(const nlohmann::json& record, const TaskSpec& source, const TaskSpec& target, const std::string& file,
                          const std::string& where) {
  SearchFileCheck(source, target, file).mapping(record, where, 1e300);
}

}  // namespace game
