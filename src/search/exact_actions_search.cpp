#include "search/exact_actions_search.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "search/genetic_operators.h"
#include "util/errors.h"
#include "util/json_text.h"

namespace game {

namespace {

constexpr int kNoveltyTries = 100;  // gene redraws, then uniform draws, to find an unsolved state mapping
constexpr int kParentRedraws = 10;  // as GAME

std::vector<int> random_state(const MappingSpace& space, Rng& rng) {
  std::vector<int> state;
  for (int j = 0; j < space.target_variables; ++j) state.push_back(static_cast<int>(rng.below(static_cast<std::uint64_t>(space.source_variables))));
  return state;
}

void redraw_one_gene(std::vector<int>& genes, int values, Rng& rng) {
  if (genes.empty()) return;
  genes[rng.below(genes.size())] = static_cast<int>(rng.below(static_cast<std::uint64_t>(values)));
}

// The state genes alone, for GAME's operators (an empty action chromosome is left alone).
IntertaskMapping state_only(const IntertaskMapping& m) { return {m.state, {}}; }

// Solves state mappings once each and keeps the best mapping in the log.
class Solver {
 public:
  Solver(SearchLog& log, const MappingSpace& space)
      : log_(log), space_(space), total_(std::pow(static_cast<double>(space.source_variables), space.target_variables)) {}

  bool exhausted() const { return static_cast<double>(solved_.size()) >= total_; }

  // Turns `state` into a state mapping not solved before; false when none is left.
  bool make_novel(std::vector<int>& state, Rng& rng) {
    if (exhausted()) return false;
    for (int t = 0; t < kNoveltyTries; ++t) {
      log_.count_comparisons();
      if (!solved(state)) return true;
      redraw_one_gene(state, space_.source_variables, rng);
    }
    for (int t = 0; t < kNoveltyTries; ++t) {
      state = random_state(space_, rng);
      log_.count_comparisons();
      if (!solved(state)) return true;
    }
    // A small space nearly exhausted: the next unsolved state mapping in odometer order.
    for (double step = 0; step < total_; ++step) {
      int j = 0;
      while (j < space_.target_variables && ++state[static_cast<std::size_t>(j)] == space_.source_variables) state[static_cast<std::size_t>(j++)] = 0;
      log_.count_comparisons();
      if (!solved(state)) return true;
    }
    return false;
  }

  // One FE: the action genes solved exactly (u x v scores, counted), the mapping's fitness.
  double solve(const std::vector<int>& state, IntertaskMapping& out) {
    out = {state, solve_action_genes(log_, space_, state)};
    const double f = log_.uncounted_fitness(out);  // from the scores just counted
    log_.count_comparisons();
    const bool better = !have_best_ || f > best_;
    log_.count_fes(1, better ? f : best_);
    if (better) {
      have_best_ = true;
      best_ = f;
      log_.set_best(out, f);
    }
    solved_.insert(IntertaskMapping{state, {}}.state_id());
    return f;
  }

 private:
  bool solved(const std::vector<int>& state) const { return solved_.count(IntertaskMapping{state, {}}.state_id()) > 0; }

  SearchLog& log_;
  MappingSpace space_;
  double total_;
  std::unordered_set<std::string> solved_;
  bool have_best_ = false;
  double best_ = 0;
};

void run_game(const GameSettings& s, Solver& solver, SearchLog& log, const MappingSpace& space, long budget_fes, Rng& rng) {
  long& comparisons = log.comparison_counter();
  std::vector<IntertaskMapping> population;
  std::vector<double> scores;
  for (int i = 0; i < s.population && log.fes() < budget_fes; ++i) {
    std::vector<int> state = random_state(space, rng);
    if (!solver.make_novel(state, rng)) break;
    IntertaskMapping m;
    scores.push_back(solver.solve(state, m));
    population.push_back(std::move(m));
  }
  auto can_go_on = [&] { return log.fes() < budget_fes && !solver.exhausted(); };
  while (can_go_on()) {
    const std::vector<std::size_t> order = rank_by_fitness(scores, comparisons);
    std::vector<IntertaskMapping> next;
    std::vector<double> next_scores;
    for (int e = 0; e < s.elite && e < static_cast<int>(population.size()); ++e) {
      next.push_back(population[order[static_cast<std::size_t>(e)]]);
      next_scores.push_back(scores[order[static_cast<std::size_t>(e)]]);
    }
    bool stop = false;
    while (!stop && static_cast<int>(next.size()) < s.population && can_go_on()) {
      const std::size_t first = tournament(scores, s.tournament, rng, comparisons);
      std::size_t second = first;
      for (int attempt = 0; attempt < kParentRedraws; ++attempt) {
        second = tournament(scores, s.tournament, rng, comparisons);
        ++comparisons;
        if (population[second].state != population[first].state) break;
      }
      const IntertaskMapping p1 = state_only(population[first]), p2 = state_only(population[second]);
      std::vector<IntertaskMapping> children;
      if (rng.uniform() < s.crossover_rate) {
        ++comparisons;
        if (s.crossover == CrossoverKind::OnePoint) {
          auto [c1, c2] = one_point_crossover(p1, p2, Chromosome::State, rng);
          children = {c1, c2};
        } else {
          children = {fusion_crossover(p1, scores[first], p2, scores[second], Chromosome::State, rng)};
        }
      } else {
        children = {p1, p2};
      }
      for (auto& child : children) {
        if (static_cast<int>(next.size()) >= s.population || !can_go_on()) break;
        uniform_mutation(child, s.mutation_rate, space, rng);
        ++comparisons;
        if (!solver.make_novel(child.state, rng)) {
          stop = true;
          break;
        }
        IntertaskMapping solved;
        next_scores.push_back(solver.solve(child.state, solved));
        next.push_back(std::move(solved));
      }
    }
    population = std::move(next);
    scores = std::move(next_scores);
    log.log_generation(*std::max_element(scores.begin(), scores.end()));
    if (stop) break;
  }
}

void run_rmhc(Solver& solver, SearchLog& log, const MappingSpace& space, long budget_fes, Rng& rng) {
  std::vector<int> parent = random_state(space, rng);
  if (!solver.make_novel(parent, rng)) return;
  IntertaskMapping solved;
  double parent_fitness = solver.solve(parent, solved);
  while (log.fes() < budget_fes && !solver.exhausted()) {
    std::vector<int> child = parent;
    redraw_one_gene(child, space.source_variables, rng);
    log.count_comparisons(2);  // the mutation, and child against parent
    if (!solver.make_novel(child, rng)) break;
    const double child_fitness = solver.solve(child, solved);
    if (child_fitness > parent_fitness) {
      parent = std::move(child);
      parent_fitness = child_fitness;
    }
  }
}

}  // namespace

std::vector<int> solve_action_genes(SearchLog& log, const MappingSpace& space, const std::vector<int>& state,
                                    std::vector<std::vector<double>>* scores_out) {
  std::vector<int> action(static_cast<std::size_t>(space.target_actions), 0);
  if (scores_out)
    scores_out->assign(static_cast<std::size_t>(space.target_actions), std::vector<double>(static_cast<std::size_t>(space.source_actions)));
  for (int a = 0; a < space.target_actions; ++a) {
    double best = 0;
    for (int b = 0; b < space.source_actions; ++b) {
      const double score = log.score_action(state, a, b);
      if (scores_out) (*scores_out)[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] = score;
      log.count_comparisons();
      if (b == 0 || score > best) {  // strictly better: ties go to the lowest index
        best = score;
        action[static_cast<std::size_t>(a)] = b;
      }
    }
  }
  return action;
}

ExactActionsSettings ExactActionsSettings::from_json(const nlohmann::json& j) {
  if (!j.is_object()) throw InputError(fmt::format("exact-actions settings must be a JSON object, got {}", brief_json(j)));
  ExactActionsSettings s;
  nlohmann::json game = nlohmann::json::object();
  for (const auto& [key, v] : j.items()) {
    if (key == "search") {
      if (!v.is_string()) throw InputError(fmt::format("exact-actions settings: 'search' has the wrong type ({})", brief_json(v)));
      s.search = v.get<std::string>();
    } else {
      game[key] = v;
    }
  }
  s.game = GameSettings::from_json(game, "exact-actions settings", GameSettings{});
  return s;
}

nlohmann::json ExactActionsSettings::to_json() const {
  nlohmann::json j = {{"search", search}};
  if (search == "game") j.update(game.to_json());
  return j;
}

ExactActionsSearch::ExactActionsSearch(const ExactActionsSettings& s) : settings_(s) {
  if (s.search != "game" && s.search != "rmhc") throw InputError(fmt::format("exact-actions: search must be 'game' or 'rmhc', got '{}'", s.search));
  if (s.search == "game") GameSearch check(s.game);  // validates GAME's settings
}

nlohmann::json ExactActionsSearch::settings_json() const { return settings_.to_json(); }

SearchResult ExactActionsSearch::run(MappingFitness& fitness, long budget_fes, std::uint64_t seed) const {
  if (budget_fes < 1) throw InputError(fmt::format("exact-actions: the FE budget must be >= 1, got {}", budget_fes));
  const MappingSpace space = fitness.space();
  Rng rng(seed);
  SearchLog log(name(), fitness);
  Solver solver(log, space);
  if (settings_.search == "rmhc")
    run_rmhc(solver, log, space, budget_fes, rng);
  else
    run_game(settings_.game, solver, log, space, budget_fes, rng);
  return log.finish();
}

}  // namespace game
