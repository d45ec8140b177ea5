#include "experiments/runner/searcher_config.h"

#include <algorithm>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "search/searcher_factory.h"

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
    if (!v.is_number_integer() || v.get<long>() < 1 || v.get<long>() > max)
      reader.fail("searchers", fmt::format("{}: '{}' must be an integer in [1, {}], got {}", name, key, max, v.dump()));
  }
}

}  // namespace

void read_searchers(ConfigReader& reader, SearcherSettings& out, const std::vector<std::string>& required) {
  const nlohmann::json& searchers = reader.raw("searchers");
  if (searchers.is_null()) return;
  if (!searchers.is_object() || searchers.empty())
    reader.fail("searchers", fmt::format("must name at least one searcher, e.g. {{\"game\": {{}}}}, got {}", searchers.dump()));
  const std::vector<std::string> names = searcher_names();
  for (const auto& [name, settings] : searchers.items()) {
    check_budget(settings, name, reader);
    try {
      make_searcher(name, searcher_settings(settings));  // validates the name and settings before any work
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: searchers: {}", reader.origin(), e.what()));
    }
  }
  for (const std::string& name : required)
    if (!searchers.contains(name))
      reader.fail("searchers",
                  fmt::format("must include '{}' (the hypotheses compare {}), got {}", name, fmt::join(required, ", "), searchers.dump()));
  out.clear();
  for (const std::string& name : names)
    if (searchers.contains(name)) out.emplace_back(name, searchers.at(name));
}

nlohmann::json searchers_json(const SearcherSettings& searchers) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, settings] : searchers) {
    j[name] = make_searcher(name, searcher_settings(settings))->settings_json();
    for (const char* key : kBudgetKeys)
      if (settings.contains(key)) j[name][key] = settings.at(key);
  }
  return j;
}

std::vector<SearchPlan> search_plans(const SearcherSettings& searchers, int trials, long fes) {
  std::vector<SearchPlan> plans;
  for (const auto& [name, settings] : searchers) {
    const nlohmann::json own = searcher_settings(settings);
    const int searcher_trials = make_searcher(name, own)->deterministic() ? 1 : settings.value("trials", trials);
    plans.push_back({name, own, searcher_trials, settings.value("fes", fes)});
  }
  return plans;
}

std::vector<std::string> searcher_list(const SearcherSettings& searchers) {
  std::vector<std::string> names;
  for (const auto& [name, settings] : searchers) names.push_back(name);
  return names;
}

}  // namespace game
