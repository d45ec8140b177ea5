#pragma once
// GAME: the paper's non-binary genetic algorithm over intertask mappings.
//   - uniform random initial population of `population` mappings (each one FE);
//   - per generation: the top `elite` mappings survive unchanged (not re-evaluated); the rest
//     are children: two parents by tournaments of `tournament` drawn with replacement, the
//     second redrawn until the two differ (up to 10 tries: a converged population may leave
//     no choice);
//     with probability `crossover_rate` a crossover inside one chromosome, state or action with
//     equal odds (one-point: two children; fusion: one), else the parents are copied; then each
//     child's genes mutate with rate `mutation_rate`; every child costs one FE;
//   - generational replacement; the search stops when the FE budget is spent (the last
//     generation may be cut short).
// Comparisons: k - 1 per tournament, one per distinct-parent check, one per crossover, one
// per mutated child, and every comparison of the elitist sort.
// The defaults are the paper's settings of its first experiment (pop 10, p_c 0.8, p_m 0.14,
// fusion, k 4, top-1); a domain's config gives its own (experiments/runner/*_config.cpp).

#include "search/searcher.h"

namespace game {

enum class CrossoverKind { OnePoint, Fusion };
const char* crossover_name(CrossoverKind kind);
// "one-point" or "fusion"; throws InputError otherwise.
CrossoverKind parse_crossover(const std::string& name);
class ConfigReader;
// The settings key "crossover" into `out` when present (util/config_reader.h).
void read_crossover(ConfigReader& reader, CrossoverKind& out);

struct GameSettings {
  int population = 10;
  double crossover_rate = 0.8;
  double mutation_rate = 0.14;
  CrossoverKind crossover = CrossoverKind::Fusion;
  int tournament = 4;
  int elite = 1;

  // The keys population, crossover_rate, mutation_rate, crossover ("fusion" | "one-point"),
  // tournament and elite over `base`; an unknown key is refused naming `origin` and the key
  // ('game.KEY'); a value of the wrong type throws nlohmann::json's type error for the caller
  // to name. The values are checked by GameSearch's constructor.
  static GameSettings from_json(const nlohmann::json& j, const std::string& origin, GameSettings base);
  nlohmann::json to_json() const;
};

class GameSearch final : public Searcher {
 public:
  // Throws InputError naming the first setting out of range.
  explicit GameSearch(const GameSettings& settings);
  std::string name() const override { return "game"; }
  nlohmann::json settings_json() const override;
  SearchResult run(MappingFitness& fitness, long budget_fes, std::uint64_t seed) const override;

 private:
  GameSettings settings_;
};

}  // namespace game
