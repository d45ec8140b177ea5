#include "search/game_search.h"

#include <algorithm>
#include <numeric>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "search/genetic_operators.h"
#include "util/errors.h"

namespace game {

namespace {
// Tournaments drawn for a second parent different from the first before giving up (a
// converged population may hold one mapping only).
constexpr int kParentRedraws = 10;
}  // namespace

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
    if (key == "population")
      base.population = v.get<int>();
    else if (key == "crossover_rate")
      base.crossover_rate = v.get<double>();
    else if (key == "mutation_rate")
      base.mutation_rate = v.get<double>();
    else if (key == "crossover")
      base.crossover = parse_crossover(v.get<std::string>());
    else if (key == "tournament")
      base.tournament = v.get<int>();
    else if (key == "elite")
      base.elite = v.get<int>();
    else
      throw InputError(
          fmt::format("{}: unknown key 'game.{}' (known: population, crossover_rate, mutation_rate, crossover, tournament, elite)", origin, key));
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
  const MappingSpace space = fitness.space();
  Rng rng(seed);
  SearchLog log(name(), fitness);
  long& comparisons = log.comparison_counter();

  std::vector<IntertaskMapping> population;
  for (int i = 0; i < settings_.population && i < budget_fes; ++i) population.push_back(random_mapping(space, rng));
  std::vector<double> scores = log.evaluate_batch(population);

  while (log.fes() < budget_fes) {
    // Elitism: a full sort by fitness, counting the comparator's calls.
    const std::vector<std::size_t> order = rank_by_fitness(scores, comparisons);
    // The children of a generation are made first (from the parents' scores) and evaluated as
    // one batch; the FEs they will use count against the budget as they are made.
    std::vector<IntertaskMapping> next;
    std::vector<double> next_scores;
    for (int e = 0; e < settings_.elite; ++e) {
      next.push_back(population[order[static_cast<std::size_t>(e)]]);
      next_scores.push_back(scores[order[static_cast<std::size_t>(e)]]);
    }
    std::vector<IntertaskMapping> brood;
    std::vector<long> made_at;
    auto budget_left = [&] { return log.fes() + static_cast<long>(brood.size()) < budget_fes; };

    while (static_cast<int>(next.size() + brood.size()) < settings_.population && budget_left()) {
      const std::size_t first = tournament(scores, settings_.tournament, rng, comparisons);
      std::size_t second = first;
      for (int attempt = 0; attempt < kParentRedraws; ++attempt) {
        second = tournament(scores, settings_.tournament, rng, comparisons);
        ++comparisons;  // are the parents different mappings?
        if (population[second] != population[first]) break;
      }
      std::vector<IntertaskMapping> children;
      if (rng.uniform() < settings_.crossover_rate) {
        ++comparisons;
        const Chromosome chromosome = rng.uniform() < 0.5 ? Chromosome::State : Chromosome::Action;
        if (settings_.crossover == CrossoverKind::OnePoint) {
          auto [c1, c2] = one_point_crossover(population[first], population[second], chromosome, rng);
          children = {c1, c2};
        } else {
          children = {fusion_crossover(population[first], scores[first], population[second], scores[second], chromosome, rng)};
        }
      } else {
        children = {population[first], population[second]};
      }
      for (auto& child : children) {
        if (static_cast<int>(next.size() + brood.size()) >= settings_.population || !budget_left()) break;
        uniform_mutation(child, settings_.mutation_rate, space, rng);
        ++comparisons;
        brood.push_back(std::move(child));
        made_at.push_back(comparisons);
      }
    }
    const std::vector<double> brood_scores = log.evaluate_batch(brood, made_at);
    next.insert(next.end(), std::make_move_iterator(brood.begin()), std::make_move_iterator(brood.end()));
    next_scores.insert(next_scores.end(), brood_scores.begin(), brood_scores.end());
    population = std::move(next);
    scores = std::move(next_scores);
    log.log_generation(*std::max_element(scores.begin(), scores.end()));
  }
  return log.finish();
}

}  // namespace game
