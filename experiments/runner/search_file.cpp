#include "experiments/runner/search_file.h"

#include <cmath>

#include <fmt/format.h>

#include "util/errors.h"
#include "util/json_integer.h"
#include "util/json_text.h"

namespace game {

namespace {

class SearchFileCheck {
 public:
  SearchFileCheck(const TaskSpec& source, const TaskSpec& target, const std::string& file) : source_(source), target_(target), file_(file) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw IoError(fmt::format("{}: {} {} (remove it to run the search again)", file_, where, what));
  }

  const nlohmann::json& field(const nlohmann::json& object, const char* key, const std::string& where) const {
    if (!object.is_object() || !object.contains(key)) fail(where, fmt::format("has no '{}'", key));
    return object.at(key);
  }

  void number(const nlohmann::json& object, const char* key, const std::string& where) const {
    const nlohmann::json& v = field(object, key, where);
    if (!v.is_number() || !std::isfinite(v.get<double>())) fail(where, fmt::format("'{}' must be a finite number, got {}", key, brief_json(v)));
  }

  void count(const nlohmann::json& object, const char* key, const std::string& where) const {
    const nlohmann::json& v = field(object, key, where);
    if (!json_integer_within(v, 0, 9.2e18)) fail(where, fmt::format("'{}' must be a count (an integer >= 0), got {}", key, brief_json(v)));
  }

  void genes(const nlohmann::json& object, const char* key, std::size_t length, int values, const std::string& where) const {
    const nlohmann::json& v = field(object, key, where);
    bool ok = v.is_array() && v.size() == length;
    for (std::size_t k = 0; ok && k < length; ++k) ok = json_integer_within(v[k], 0, values - 1);
    if (!ok) fail(where, fmt::format("'{}' must be {} integers in [0, {}], got {}", key, length, values - 1, brief_json(v)));
  }

  // A mapping from target to source: its state and action genes, and its fitness.
  void mapping(const nlohmann::json& object, const std::string& where) const {
    if (!object.is_object()) fail(where, fmt::format("must be an object, got {}", brief_json(object)));
    genes(object, "state", static_cast<std::size_t>(target_.num_state_variables()), source_.num_state_variables(), where);
    genes(object, "action", static_cast<std::size_t>(target_.num_actions()), source_.num_actions(), where);
    number(object, "fitness", where);
  }

  void numbers(const nlohmann::json& v, const std::string& where, const char* key) const {
    bool ok = v.is_array();
    for (std::size_t k = 0; ok && k < v.size(); ++k) ok = v[k].is_number() && std::isfinite(v[k].get<double>());
    if (!ok) fail(where, fmt::format("'{}' must be a list of finite numbers", key));
  }

  void trial(const nlohmann::json& t, const std::string& where, bool other_objective) const {
    if (!t.is_object()) fail(where, fmt::format("must be an object, got {}", brief_json(t)));
    mapping(t, where);
    for (const char* key : {"fes", "comparisons", "fes_to_best", "comparisons_to_best", "network_tuples", "network_tuples_to_best"}) count(t, key, where);
    numbers(field(t, "trace", where), where, "trace");
    if (other_objective) number(t, "paper_fitness", where);
    if (t.contains("action_scores")) {
      const nlohmann::json& scores = t.at("action_scores");
      if (!scores.is_array() || scores.size() != static_cast<std::size_t>(target_.num_actions()))
        fail(where, fmt::format("'action_scores' must hold one row per target action ({})", target_.num_actions()));
      for (const auto& row : scores) {
        numbers(row, where, "action_scores");
        if (row.size() != static_cast<std::size_t>(source_.num_actions()))
          fail(where, fmt::format("'action_scores' rows must hold one score per source action ({})", source_.num_actions()));
      }
    }
    if (t.contains("archive")) {
      const nlohmann::json& archive = t.at("archive");
      if (!archive.is_array()) fail(where, "'archive' must be a list of cells");
      for (std::size_t c = 0; c < archive.size(); ++c) mapping(archive[c], fmt::format("{} archive cell {}", where, c));
    }
  }

 private:
  const TaskSpec& source_;
  const TaskSpec& target_;
  const std::string& file_;
};

}  // namespace

void check_search_file(const nlohmann::json& search, int trials, bool paper_fitness_recorded, const TaskSpec& source, const TaskSpec& target,
                       const std::string& file) {
  const SearchFileCheck check(source, target, file);
  if (!search.is_object()) check.fail("the search", fmt::format("must be a JSON object, got {}", brief_json(search)));
  const nlohmann::json& list = check.field(search, "trials", "the search");
  if (!list.is_array() || list.size() != static_cast<std::size_t>(trials))
    check.fail("the search", fmt::format("'trials' must be a list of the plan's {} trials, got {}", trials, brief_json(list)));
  for (std::size_t t = 0; t < list.size(); ++t) check.trial(list[t], fmt::format("trial {}", t), paper_fitness_recorded);
}

void check_mapping_record(const nlohmann::json& record, const TaskSpec& source, const TaskSpec& target, const std::string& file,
                          const std::string& where) {
  SearchFileCheck(source, target, file).mapping(record, where);
}

}  // namespace game
