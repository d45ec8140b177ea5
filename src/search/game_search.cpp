#include "search/game_search.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "search/game_population.h"
#include "util/errors.h"
#include "util/json_integer.h"

namespace game {

const char* crossover_name(CrossoverKind kind) { return kind == CrossoverKind::OnePoint ? "one-point" : "fusion"; }

CrossoverKind parse_crossover(const std::string& name) {
  if (name == "one-point") return CrossoverKind::OnePoint;
  if (name == "fusion") return CrossoverKind::Fusion;
  throw InputError(fmt::format("crossover must be 'one-point' or 'fusion', got '{}'", name));
}

GameSearch::GameSearch(const GameSettings& s) : settings_(s) {
  if (s.population < 2) throw InputError(fmt::format("game: population must be >= 2, got {}", s.population));
  if (!(s.crossover_rate >= 0 && s.crossover_rate <= 1))
    throw InputError(fmt::format("game: crossover rate must be in [0, 1], got {}", s.crossover_rate));
  if (!(s.mutation_rate >= 0 && s.mutation_rate <= 1))
    throw InputError(fmt::format("game: mutation rate must be in [0, 1], got {}", s.mutation_rate));
  if (s.tournament < 1) throw InputError(fmt::format("game: tournament size must be >= 1, got {}", s.tournament));
  if (s.elite < 0 || s.elite >= s.population)
    throw InputError(fmt::format("game: elite must be in 0..population-1 ({}), got {}", s.population - 1, s.elite));
}

GameSettings GameSettings::from_json(const nlohmann::json& j, const std::string& origin, GameSettings base) {
  if (!j.is_object()) throw InputError(fmt::format("{}: 'game' must be an object, got {}", origin, j.dump()));
  for (const auto& [key, v] : j.items()) {
    try {
      if (key == "population")
        base.population = json_integer<int>(v, "game.population");
      else if (key == "crossover_rate")
        base.crossover_rate = v.get<double>();
      else if (key == "mutation_rate")
        base.mutation_rate = v.get<double>();
      else if (key == "crossover")
        base.crossover = parse_crossover(v.get<std::string>());
      else if (key == "tournament")
        base.tournament = json_integer<int>(v, "game.tournament");
      else if (key == "elite")
        base.elite = json_integer<int>(v, "game.elite");
      else
        throw InputError(
            fmt::format("{}: unknown key 'game.{}' (known: population, crossover_rate, mutation_rate, crossover, tournament, elite)", origin, key));
    } catch (const nlohmann::json::exception&) {
      throw InputError(fmt::format("{}: 'game.{}' has the wrong type ({})", origin, key, v.dump()));
    }
  }
  return base;
}

nlohmann::json GameSettings::to_json() const {
  return {{"population", population},       {"crossover_rate", crossover_rate},
          {"mutation_rate", mutation_rate}, {"crossover", crossover_name(crossover)},
          {"tournament", tournament},       {"elite", elite}};
}

nlohmann::json GameSearch::settings_json() const { return settings_.to_json(); }

SearchResult GameSearch::run(MappingFitness& fitness, long budget_fes, std::uint64_t seed) const {
  if (budget_fes < 1) throw InputError(fmt::format("game: the FE budget must be >= 1, got {}", budget_fes));
  SearchLog log(name(), fitness);
  GamePopulation population(settings_, log, fitness.space(), budget_fes, seed);
  while (!population.spent(budget_fes)) population.generation(budget_fes);
  return log.finish();
}

}  // namespace game
