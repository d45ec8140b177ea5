#pragma once
// Exact action genes (`--algo exact-actions`). The fitness is separable in the action genes:
// for fixed state genes, fitness = mean over target actions a of action_score(state, a,
// action[a]), and the terms do not interact, so the best action genes for those state genes
// are, for each target action, the source action with the highest action_score (ties to the
// lowest index). This searcher searches the state genes only and solves the action genes
// exactly for every state mapping it evaluates.
//
// The state search (`search`):
//   - "game" (default): GAME on the state chromosome, GAME's operators and settings
//     (GameSearch's header): a uniform random initial population, the top `elite` kept,
//     tournaments of `tournament` with the distinct-parent check, with probability
//     `crossover_rate` a crossover of the state chromosome (fusion or one-point), then
//     GAME's uniform mutation of the state genes with rate `mutation_rate`;
//   - "rmhc": GAME-RMHC on the state genes: one state gene redrawn per step, the child kept
//     only if strictly fitter.
//   Every state mapping is solved at most once: a child whose state genes were solved before
//   (or are already in the brood) has one random state gene redrawn, up to 100 times, then is
//   replaced by a uniform random state mapping not solved before (up to 100 draws). When no
//   unsolved state mapping is left (the n^m state mappings are all solved, as MASTER solves
//   them) the search stops before its budget: it has the best mapping for certain.
//
// What it costs, counted through SearchLog:
//   - network-tuple evaluations: each state mapping solved scores all u x v single action
//     mappings with SearchLog::score_action, u x v blocks, the same data pass MASTER makes
//     per state mapping (with the real fitness, v x m x N tuples for N source tuples, about
//     u times what one GAME FE costs);
//   - FEs: one per state mapping solved (one full mapping assembled: its action genes
//     solved, its fitness taken from the scores already counted, no further cost). The FE
//     budget is the number of state mappings solved;
//   - comparisons: one per single action score (the argmax, as MASTER counts them), one per
//     solved mapping against the best, and for the "game" search GAME's (tournaments,
//     parent checks, crossovers, mutations, the elitist sort); for "rmhc" the mutation and
//     the child-parent comparison; one per novelty check of a child against the solved set.
// The fitness it reports for a mapping is MappingFitness::fitness of the assembled mapping.
//
// Measured (10 trials, 240 FEs, the main job's Mountain Car data): the best mapping in 10/10
// trials after 2.8 M network-tuple evaluations on average, at most 5.0 M (all 16 state
// mappings: MASTER's whole count), where GAME needs 15.0 M to its best and GAME-RMHC 7.7 M.
// Where the collapse onto one source action is the answer, a GAME or RMHC FE costs only that
// action's tuples while a solved state mapping pays for every source action's: on a reduced
// Keepaway 3v2 -> 4v3 problem (0.5 simulated hours of source data, one tiny network per
// pair) 411 state mappings, GAME-RMHC's 2000 FEs' worth of tuples, reached 0.99744 on average
// against GAME-RMHC's 0.99778 (which had found the exact action genes, all -> Pass3, itself).

#include "search/game_search.h"
#include "search/searcher.h"

namespace game {

struct ExactActionsSettings {
  std::string search = "game";  // "game" | "rmhc"
  GameSettings game;            // for "game": GAME's settings on the state chromosome

  // The keys "search" and GAME's (population, crossover_rate, mutation_rate, crossover,
  // tournament, elite); an unknown key throws InputError naming it.
  static ExactActionsSettings from_json(const nlohmann::json& j);
  nlohmann::json to_json() const;
};

// For one set of state genes: the best source action of each target action (ties to the
// lowest index), scoring every (target action, source action) through the log (u x v
// scores, counted). scores_out, when given, receives the u x v scores [a][b].
std::vector<int> solve_action_genes(SearchLog& log, const MappingSpace& space, const std::vector<int>& state,
                                    std::vector<std::vector<double>>* scores_out = nullptr);

class ExactActionsSearch final : public Searcher {
 public:
  // Throws InputError naming the first setting out of range.
  explicit ExactActionsSearch(const ExactActionsSettings& settings = {});
  std::string name() const override { return "exact-actions"; }
  nlohmann::json settings_json() const override;
  SearchResult run(MappingFitness& fitness, long budget_fes, std::uint64_t seed) const override;

 private:
  ExactActionsSettings settings_;
};

}  // namespace game
