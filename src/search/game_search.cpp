#include "search/game_search.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "search/game_population.h"
#include "util/errors.h"
#include "util/config_reader.h"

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

void read_crossover(ConfigReader& reader, CrossoverKind& out) {
  std::string name = crossover_name(out);
  reader.read("crossover", name, {crossover_name(CrossoverKind::OnePoint), crossover_name(CrossoverKind::Fusion)});
  out = parse_crossover(name);
}

GameSettings GameSettings::from_json(const nlohmann::json& j, const std::string& origin, GameSettings base) {
  ConfigReader reader(j, origin, "game.");
  reader.read("population", base.population);
  reader.read("crossover_rate", base.crossover_rate);
  reader.read("mutation_rate", base.mutation_rate);
  read_crossover(reader, base.crossover);
  reader.read("tournament", base.tournament);
  reader.read("elite", base.elite);
  reader.refuse_unknown();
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
