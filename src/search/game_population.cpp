#include "search/game_population.h"

#include <algorithm>
#include <iterator>

#include "search/genetic_operators.h"

namespace game {

namespace {
// Tournaments drawn for a second parent different from the first before giving up (a
// converged population may hold one mapping only).
constexpr int kParentRedraws = 10;
}  // namespace

GamePopulation::GamePopulation(const GameSettings& settings, SearchLog& log, const MappingSpace& space, long budget_fes, std::uint64_t seed)
    : settings_(settings), log_(log), space_(space), rng_(seed) {
  for (int i = 0; i < settings_.population && i < budget_fes; ++i) population_.push_back(random_mapping(space_, rng_));
  scores_ = log_.evaluate_batch(population_);
}

void GamePopulation::generation(long budget_fes) {
  long& comparisons = log_.comparison_counter();
  // Elitism: a full sort by fitness, counting the comparator's calls.
  const std::vector<std::size_t> order = rank_by_fitness(scores_, comparisons);
  // The children of a generation are made first (from the parents' scores) and evaluated as
  // one batch; the FEs they will use count against the budget as they are made.
  std::vector<IntertaskMapping> next;
  std::vector<double> next_scores;
  for (int e = 0; e < settings_.elite; ++e) {
    next.push_back(population_[order[static_cast<std::size_t>(e)]]);
    next_scores.push_back(scores_[order[static_cast<std::size_t>(e)]]);
  }
  std::vector<IntertaskMapping> brood;
  std::vector<long> made_at;
  auto budget_left = [&] { return log_.fes() + static_cast<long>(brood.size()) < budget_fes; };

  while (static_cast<int>(next.size() + brood.size()) < settings_.population && budget_left()) {
    const std::size_t first = tournament(scores_, settings_.tournament, rng_, comparisons);
    std::size_t second = first;
    for (int attempt = 0; attempt < kParentRedraws; ++attempt) {
      second = tournament(scores_, settings_.tournament, rng_, comparisons);
      ++comparisons;  // are the parents different mappings?
      if (population_[second] != population_[first]) break;
    }
    std::vector<IntertaskMapping> children;
    if (rng_.uniform() < settings_.crossover_rate) {
      ++comparisons;
      const Chromosome chromosome = rng_.uniform() < 0.5 ? Chromosome::State : Chromosome::Action;
      if (settings_.crossover == CrossoverKind::OnePoint) {
        auto [c1, c2] = one_point_crossover(population_[first], population_[second], chromosome, rng_);
        children = {c1, c2};
      } else {
        children = {fusion_crossover(population_[first], scores_[first], population_[second], scores_[second], chromosome, rng_)};
      }
    } else {
      children = {population_[first], population_[second]};
    }
    for (auto& child : children) {
      if (static_cast<int>(next.size() + brood.size()) >= settings_.population || !budget_left()) break;
      uniform_mutation(child, settings_.mutation_rate, space_, rng_);
      ++comparisons;
      brood.push_back(std::move(child));
      made_at.push_back(comparisons);
    }
  }
  const std::vector<double> brood_scores = log_.evaluate_batch(brood, made_at);
  next.insert(next.end(), std::make_move_iterator(brood.begin()), std::make_move_iterator(brood.end()));
  next_scores.insert(next_scores.end(), brood_scores.begin(), brood_scores.end());
  population_ = std::move(next);
  scores_ = std::move(next_scores);
  log_.log_generation(*std::max_element(scores_.begin(), scores_.end()));
}

std::pair<IntertaskMapping, double> GamePopulation::best() const {
  const auto i = static_cast<std::size_t>(std::max_element(scores_.begin(), scores_.end()) - scores_.begin());
  return {population_[i], scores_[i]};
}

double GamePopulation::worst_fitness() const { return *std::min_element(scores_.begin(), scores_.end()); }

bool GamePopulation::immigrate(const IntertaskMapping& mapping, double fitness) {
  const auto worst = static_cast<std::size_t>(std::min_element(scores_.begin(), scores_.end()) - scores_.begin());
  log_.count_comparisons(static_cast<long>(scores_.size()));  // finding the worst, then the migrant against it
  if (!(fitness > scores_[worst])) return false;
  population_[worst] = mapping;
  scores_[worst] = fitness;
  return true;
}

}  // namespace game
