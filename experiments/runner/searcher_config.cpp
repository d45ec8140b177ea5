#include "experiments/runner/searcher_config.h"

#include <algorithm>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "objectives/objective_factory.h"
#include "search/searcher_factory.h"
#include "util/json_integer.h"

namespace game {

namespace {

constexpr const char* kBudgetKeys[] = {"fes", "trials"};

// The searcher's own settings: its object without the experiment's budget keys.
nlohmann::json searcher_settings(const nlohmann::json& settings) {
  nlohmann::json own = settings;
  if (own.is_object())
    for (const char* key : kBudgetKeys) own.erase(key);
  return own;
}

void check_budget(const nlohmann::json& settings, const std::string& name, const ConfigReader& reader) {
  if (!settings.is_object()) return;  // make_searcher names the wrong type
  for (const char* key : kBudgetKeys) {
    if (!settings.contains(key)) continue;
    const auto& v = settings.at(key);
    const long max = std::string(key) == "fes" ? 1'000'000'000L : 100'000L;
    if (!json_integer_within(v, 1, static_cast<long double>(max)))
      reader.fail("searchers", fmt::format("{}: '{}' must be an integer in [1, {}], got {}", name, key, max, brief_json(v)));
  }
}

// "rmhc@discriminative" -> ("rmhc", "discriminative"); "rmhc" -> ("rmhc", "fitness").
std::pair<std::string, std::string> searcher_and_objective(const std::string& key) {
  const std::size_t at = key.find('@');
  if (at == std::string::npos) return {key, kPaperFitness};
  return {key.substr(0, at), key.substr(at + 1)};
}

// Its inverse: the config key of a searcher maximising `objective`.
std::string plan_key(const std::string& searcher, const std::string& objective) {
  return objective == kPaperFitness ? searcher : searcher + "@" + objective;
}

void check_objective(const std::string& key, const ConfigReader& reader) {
  const auto [searcher, objective] = searcher_and_objective(key);
  const auto& known = objective_names();
  if (objective != kPaperFitness && std::find(known.begin(), known.end(), objective) != known.end()) return;
  if (objective == kPaperFitness)
    reader.fail("searchers", fmt::format("'{}': the paper's fitness is the default objective; name the searcher '{}'", key, searcher));
  reader.fail("searchers", fmt::format("'{}': unknown objective '{}' after '@' (known: {})", key, objective,
                                       fmt::join(known.begin() + 1, known.end(), ", ")));
}

// The plans' order: the registry's searchers, each with the paper's fitness first, then its
// other objectives in the objective factory's order.
std::vector<std::string> ordered_keys(const nlohmann::json& searchers) {
  std::vector<std::string> keys;
  for (const std::string& searcher : searcher_names())
    for (const std::string& objective : objective_names()) {
      const std::string key = plan_key(searcher, objective);
      if (searchers.contains(key)) keys.push_back(key);
    }
  return keys;
}

}  // namespace

void read_searchers(ConfigReader& reader, SearcherSettings& out, const std::vector<std::string>& required) {
  const nlohmann::json& searchers = reader.raw("searchers");
  if (searchers.is_null()) return;
  if (!searchers.is_object() || searchers.empty())
    reader.fail("searchers", fmt::format("must name at least one searcher, e.g. {{\"game\": {{}}}}, got {}", brief_json(searchers)));
  for (const auto& [name, settings] : searchers.items()) {
    if (name.find('@') != std::string::npos) check_objective(name, reader);
    check_budget(settings, name, reader);
    try {
      make_searcher(searcher_and_objective(name).first, searcher_settings(settings));  // validates the name and settings before any work
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: searchers: {}", reader.origin(), e.what()));
    }
  }
  for (const std::string& name : required)
    if (!searchers.contains(name))
      reader.fail("searchers",
                  fmt::format("must include '{}' (the hypotheses compare {}), got {}", name, fmt::join(required, ", "), brief_json(searchers)));
  out.clear();
  for (const std::string& key : ordered_keys(searchers)) out.emplace_back(key, searchers.at(key));
}

nlohmann::json searchers_json(const SearcherSettings& searchers) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, settings] : searchers) {
    j[name] = make_searcher(searcher_and_objective(name).first, searcher_settings(settings))->settings_json();
    for (const char* key : kBudgetKeys)
      if (settings.contains(key)) j[name][key] = settings.at(key);
  }
  return j;
}

std::vector<SearchPlan> search_plans(const SearcherSettings& searchers, int trials, long fes) {
  std::vector<SearchPlan> plans;
  for (const auto& [name, settings] : searchers) {
    const auto [searcher, objective] = searcher_and_objective(name);
    const nlohmann::json own = searcher_settings(settings);
    const int searcher_trials = make_searcher(searcher, own)->deterministic() ? 1 : settings.value("trials", trials);
    plans.push_back({name, searcher, objective, own, searcher_trials, settings.value("fes", fes)});
  }
  return plans;
}

std::vector<std::string> searcher_list(const SearcherSettings& searchers) {
  std::vector<std::string> names;
  for (const auto& [name, settings] : searchers) names.push_back(name);
  return names;
}

}  // namespace game
