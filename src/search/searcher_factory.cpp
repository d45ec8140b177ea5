#include "search/searcher_factory.h"

#include <algorithm>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "search/exact_actions_search.h"
#include "search/game_search.h"
#include "search/map_elites_search.h"
#include "search/master_search.h"
#include "search/rmhc_search.h"
#include "util/errors.h"
#include "util/json_text.h"
#include "util/name_registry.h"

namespace game {

namespace {

// Reads `key` of `settings` into `out` when present; refuses a value of another type.
template <typename T>
void read(const nlohmann::json& settings, const std::string& searcher, const char* key, T& out) {
  if (!settings.contains(key)) return;
  try {
    out = settings.at(key).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw InputError(fmt::format("{} settings: '{}' has the wrong type ({})", searcher, key, brief_json(settings.at(key))));
  }
}

void refuse_unknown_keys(const nlohmann::json& settings, const std::string& searcher, const std::vector<std::string>& known) {
  if (!settings.is_object()) throw InputError(fmt::format("{} settings must be a JSON object, got {}", searcher, brief_json(settings)));
  for (const auto& [key, value] : settings.items())
    if (std::find(known.begin(), known.end(), key) == known.end())
      throw InputError(fmt::format("{} settings: unknown key '{}' (known: {})", searcher, key, fmt::join(known, ", ")));
}

std::unique_ptr<Searcher> make_game(const nlohmann::json& settings) {
  try {
    return std::make_unique<GameSearch>(GameSettings::from_json(settings, "game settings", GameSettings{}));
  } catch (const nlohmann::json::exception&) {
    throw InputError(fmt::format("game settings: a value has the wrong type in {}", brief_json(settings)));
  }
}

std::unique_ptr<Searcher> make_rmhc(const nlohmann::json& settings) {
  refuse_unknown_keys(settings, "rmhc", {});
  return std::make_unique<RmhcSearch>();
}

std::unique_ptr<Searcher> make_master(const nlohmann::json& settings) {
  refuse_unknown_keys(settings, "master", {"limit", "force"});
  MasterSettings s;
  read(settings, "master", "limit", s.limit);
  read(settings, "master", "force", s.force);
  return std::make_unique<MasterSearch>(s);
}

// The registry, in the order names are listed: the built-in searchers, then any registered.
NameRegistry<SearcherFactory>& registry() {
  static NameRegistry<SearcherFactory> searchers{"algorithm", {
      {"game", make_game},
      {"rmhc", make_rmhc},
      {"master", make_master},
      {"exact-actions", [](const nlohmann::json& s) { return std::make_unique<ExactActionsSearch>(ExactActionsSettings::from_json(s)); }},
      {"map-elites", [](const nlohmann::json& s) { return std::make_unique<MapElitesSearch>(MapElitesSettings::from_json(s)); }},
  }};
  return searchers;
}

}  // namespace

void register_searcher(const std::string& name, SearcherFactory factory) { registry().add(name, std::move(factory)); }

std::vector<std::string> searcher_names() { return registry().names(); }

std::unique_ptr<Searcher> make_searcher(const std::string& name, const nlohmann::json& settings) {
  // "exact_actions": true on GAME or RMHC is exact-actions with that state search.
  if ((name == "game" || name == "rmhc") && settings.is_object() && settings.contains("exact_actions")) {
    bool exact = false;
    read(settings, name, "exact_actions", exact);
    nlohmann::json rest = settings;
    rest.erase("exact_actions");
    if (exact) {
      if (name == "rmhc") refuse_unknown_keys(rest, "rmhc", {});  // RMHC has no settings, with exact actions or without
      rest["search"] = name;
      return make_searcher("exact-actions", rest);
    }
    return make_searcher(name, rest);
  }
  return registry().find(name)(settings);
}

}  // namespace game
