#include "search/genetic_operators.h"

#include <algorithm>
#include <numeric>

namespace game {

namespace {

std::vector<int>& genes(IntertaskMapping& m, Chromosome c) { return c == Chromosome::State ? m.state : m.action; }
const std::vector<int>& genes(const IntertaskMapping& m, Chromosome c) { return c == Chromosome::State ? m.state : m.action; }

}  // namespace

IntertaskMapping random_mapping(const MappingSpace& space, Rng& rng) {
  IntertaskMapping m;
  for (int j = 0; j < space.target_variables; ++j) m.state.push_back(static_cast<int>(rng.below(static_cast<std::uint64_t>(space.source_variables))));
  for (int i = 0; i < space.target_actions; ++i) m.action.push_back(static_cast<int>(rng.below(static_cast<std::uint64_t>(space.source_actions))));
  return m;
}

std::pair<IntertaskMapping, IntertaskMapping> one_point_crossover(const IntertaskMapping& p1, const IntertaskMapping& p2, Chromosome chromosome,
                                                                  Rng& rng) {
  IntertaskMapping c1 = p1, c2 = p2;
  const std::size_t length = genes(p1, chromosome).size();
  if (length < 2) return {c1, c2};
  const std::size_t cut = 1 + rng.below(length - 1);
  for (std::size_t g = cut; g < length; ++g) {
    genes(c1, chromosome)[g] = genes(p2, chromosome)[g];
    genes(c2, chromosome)[g] = genes(p1, chromosome)[g];
  }
  return {c1, c2};
}

IntertaskMapping fusion_crossover(const IntertaskMapping& p1, double f1, const IntertaskMapping& p2, double f2, Chromosome chromosome, Rng& rng) {
  IntertaskMapping child = f2 > f1 ? p2 : p1;
  const double take_first = f1 + f2 > 0 ? f1 / (f1 + f2) : 0.5;
  auto& out = genes(child, chromosome);
  const auto& a = genes(p1, chromosome);
  const auto& b = genes(p2, chromosome);
  for (std::size_t g = 0; g < out.size(); ++g) out[g] = a[g] == b[g] ? a[g] : (rng.uniform() < take_first ? a[g] : b[g]);
  return child;
}

bool uniform_mutation(IntertaskMapping& mapping, double rate, const MappingSpace& space, Rng& rng) {
  bool changed = false;
  for (auto& g : mapping.state)
    if (rng.uniform() < rate) {
      const int old = g;
      g = static_cast<int>(rng.below(static_cast<std::uint64_t>(space.source_variables)));
      changed |= g != old;
    }
  for (auto& g : mapping.action)
    if (rng.uniform() < rate) {
      const int old = g;
      g = static_cast<int>(rng.below(static_cast<std::uint64_t>(space.source_actions)));
      changed |= g != old;
    }
  return changed;
}

std::vector<std::size_t> rank_by_fitness(const std::vector<double>& scores, long& comparisons) {
  std::vector<std::size_t> order(scores.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    ++comparisons;
    return scores[a] > scores[b];
  });
  return order;
}

std::size_t tournament(const std::vector<double>& fitness, int k, Rng& rng, long& comparisons) {
  std::size_t best = rng.below(fitness.size());
  for (int i = 1; i < k; ++i) {
    const std::size_t challenger = rng.below(fitness.size());
    ++comparisons;
    if (fitness[challenger] > fitness[best]) best = challenger;
  }
  return best;
}

}  // namespace game
